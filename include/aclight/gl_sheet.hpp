// Pictures for people (docs/gpu.md "Pictures"): text labels and contact sheets drawn with cairo
// (DejaVu Sans), for `render --compare` and `demo`.
#pragma once

#include <string>
#include <vector>

#include "aclight/image.hpp"
#include "aclight/types.hpp"

namespace aclight {

// Draws `text` at (x, y) (top-left of the text box) in `color` with a translucent backing box.
void draw_label(RgbaImage& image, int x, int y, const std::string& text, double size_px,
                Color8 color = Color8{255, 255, 255, 255});
// A grid of equally sized tiles with column titles above and row titles on the left.
RgbaImage compose_sheet(const std::vector<std::vector<RgbaImage>>& rows,
                        const std::vector<std::string>& row_titles,
                        const std::vector<std::string>& column_titles, const std::string& title);

}  // namespace aclight
