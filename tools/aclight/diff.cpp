// `aclight diff A.png B.png [--json]`: colour-bias report of B against A (docs/diff.md).
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "aclight/image_diff.hpp"
#include "command.hpp"

inline namespace ACLIGHT_FILE_LOCAL {

struct DiffArgs {
  std::string a, b;
  bool json = false;
};

int run_diff(const DiffArgs& args) {
  auto a = aclight::read_png_rgba(args.a);
  if (!a) return aclight::cli::fail(a.error());
  auto b = aclight::read_png_rgba(args.b);
  if (!b) return aclight::cli::fail(b.error());
  auto d = aclight::diff_images(*a, *b);
  if (!d) return aclight::cli::fail(args.a + " vs " + args.b + ": " + d.error().message);
  const std::string verdict{aclight::warmth_verdict_name(d->verdict)};
  if (args.json) {
    nlohmann::json j;
    j["a"] = args.a;
    j["b"] = args.b;
    j["width"] = d->width;
    j["height"] = d->height;
    j["pixels"] = d->pixels;
    j["mean_shift"] = {d->mean_shift[0], d->mean_shift[1], d->mean_shift[2]};
    j["mean_delta_lab"] = {d->mean_delta_lab[0], d->mean_delta_lab[1], d->mean_delta_lab[2]};
    j["delta_e_mean"] = d->delta_e_mean;
    j["delta_e_p95"] = d->delta_e_p95;
    j["delta_e_max"] = d->delta_e_max;
    j["warmth"] = d->warmth;
    j["verdict"] = verdict;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  char line[256];
  std::cout << "B = " << args.b << " against A = " << args.a << " (" << d->width << "x" << d->height
            << ")\n";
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
  return 0;
}

aclight::cli::CommandRegistrar reg{
    "diff", "colour-bias report between two images (per-channel mean shift, dE2000, verdict)",
    [](CLI::App& app) {
      auto args = std::make_shared<DiffArgs>();
      app.add_option("A", args->a, "reference image (PNG), e.g. a retail screenshot")->required();
      app.add_option("B", args->b, "image compared with A (PNG)")->required();
      app.add_flag("--json", args->json, "print one JSON object");
      return aclight::cli::Runner{[args] { return run_diff(*args); }};
    }};

}  // namespace ACLIGHT_FILE_LOCAL
