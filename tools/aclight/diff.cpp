// `aclight diff A.png B.png [--mask M.png] [--heatmap H.png] [--json]`: colour-bias report of B
// against A, with the warmth and lightness verdicts, over the pixels the mask includes, and the
// per-pixel ΔE2000 heat map (docs/diff.md).
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "aclight/image_diff.hpp"
#include "command.hpp"

inline namespace ACLIGHT_FILE_LOCAL {

struct DiffArgs {
  std::string a, b, mask, heatmap;
  bool json = false;
};

int run_diff(const DiffArgs& args) {
  auto a = aclight::read_png_rgba(args.a);
  if (!a) return aclight::cli::fail(a.error());
  auto b = aclight::read_png_rgba(args.b);
  if (!b) return aclight::cli::fail(b.error());
  std::optional<aclight::RgbaImage> mask;
  if (!args.mask.empty()) {
    auto m = aclight::read_png_rgba(args.mask);
    if (!m) return aclight::cli::fail(m.error());
    mask = std::move(m).value();
  }
  const aclight::RgbaImage* mask_ptr = mask ? &*mask : nullptr;
  const std::string what = args.a + " vs " + args.b + (mask ? " (mask " + args.mask + ")" : "");
  auto d = aclight::diff_images(*a, *b, mask_ptr);
  if (!d) return aclight::cli::fail(what + ": " + d.error().message);
  if (!args.heatmap.empty()) {
    auto heat = aclight::delta_e_heatmap(*a, *b, mask_ptr);
    if (!heat) return aclight::cli::fail(what + ": " + heat.error().message);
    const aclight::Status written = aclight::write_png_rgba(args.heatmap, *heat);
    if (!written) return aclight::cli::fail(written.error());
  }
  const std::string verdict{aclight::warmth_verdict_name(d->verdict)};
  const std::string brightness{aclight::brightness_verdict_name(d->brightness)};
  if (args.json) {
    nlohmann::json j;
    j["a"] = args.a;
    j["b"] = args.b;
    j["mask"] = mask ? nlohmann::json(args.mask) : nlohmann::json(nullptr);
    j["heatmap"] = args.heatmap.empty() ? nlohmann::json(nullptr) : nlohmann::json(args.heatmap);
    j["width"] = d->width;
    j["height"] = d->height;
    j["pixels"] = d->pixels;
    j["masked"] = d->masked;
    j["mean_shift"] = {d->mean_shift[0], d->mean_shift[1], d->mean_shift[2]};
    j["mean_delta_lab"] = {d->mean_delta_lab[0], d->mean_delta_lab[1], d->mean_delta_lab[2]};
    j["delta_e_mean"] = d->delta_e_mean;
    j["delta_e_p95"] = d->delta_e_p95;
    j["delta_e_max"] = d->delta_e_max;
    j["warmth"] = d->warmth;
    j["verdict"] = verdict;
    j["brightness"] = brightness;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  char line[256];
  std::cout << "B = " << args.b << " against A = " << args.a << " (" << d->width << "x" << d->height
            << ")\n";
  if (mask) {
    std::cout << "mask " << args.mask << ": " << d->pixels << " pixels compared, " << d->masked
              << " excluded\n";
  }
  std::snprintf(line, sizeof line, "mean shift B-A (bytes): R %+.3f  G %+.3f  B %+.3f\n",
                d->mean_shift[0], d->mean_shift[1], d->mean_shift[2]);
  std::cout << line;
  std::snprintf(line, sizeof line, "mean shift B-A (Lab):   L* %+.3f  a* %+.3f  b* %+.3f\n",
                d->mean_delta_lab[0], d->mean_delta_lab[1], d->mean_delta_lab[2]);
  std::cout << line;
  std::snprintf(line, sizeof line, "CIE dE2000: mean %.3f  p95 %.3f  max %.3f\n", d->delta_e_mean,
                d->delta_e_p95, d->delta_e_max);
  std::cout << line;
  std::snprintf(line, sizeof line, "verdict: B is %s than A (warmth R-B shift %+.3f bytes)\n",
                verdict == "neutral" ? "neither warmer nor cooler" : verdict.c_str(), d->warmth);
  std::cout << line;
  std::snprintf(line, sizeof line, "brightness: B is %s A (mean L* shift %+.3f, threshold %.1f)\n",
                brightness == "same" ? "as light as" : (brightness + " than").c_str(),
                d->mean_delta_lab[0], aclight::kLightnessThreshold);
  std::cout << line;
  if (!args.heatmap.empty()) std::cerr << "wrote " << args.heatmap << "\n";
  return 0;
}

aclight::cli::CommandRegistrar reg{
    "diff",
    "colour-bias report between two images (mean shift, dE2000, warmer/cooler, lighter/darker)",
    [](CLI::App& app) {
      auto args = std::make_shared<DiffArgs>();
      app.add_option("A", args->a, "reference image (PNG), e.g. a retail screenshot")->required();
      app.add_option("B", args->b, "image compared with A (PNG)")->required();
      app.add_option("--mask", args->mask,
                     "PNG the size of A: pixels where it is black or transparent are excluded");
      app.add_option("--heatmap", args->heatmap,
                     "write the per-pixel dE2000 as a PNG (grey 0..10, red at 10 and above)");
      app.add_flag("--json", args->json, "print one JSON object");
      return aclight::cli::Runner{[args] { return run_diff(*args); }};
    }};

}  // namespace ACLIGHT_FILE_LOCAL
