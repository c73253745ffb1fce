// `aclight region REGION [--json] [-o FILE]` and `aclight region REGION --encode -o FILE`. REGION
// is a client_portal.dat (record 0x13000000), a region JSON, a raw Region record, or the word
// `builtin`. --json prints the whole region in the schema of docs/dat.md "Region JSON"; -o FILE
// writes that JSON to FILE instead; --encode writes the binary Region record (what a portal dat
// would hold at 0x13000000).
#include "aclight/region.hpp"

#include <iostream>
#include <memory>
#include <span>

#include "aclight/dat.hpp"
#include "aclight/file_io.hpp"
#include "aclight/json.hpp"
#include "aclight/load_region.hpp"
#include "aclight/record_id.hpp"
#include "command.hpp"
#include "moment.hpp"

inline namespace ACLIGHT_FILE_LOCAL {

struct Args {
  std::string region;
  bool json = false;
  bool encode = false;
  bool lenient = false;
  std::string out;
};

void summary(const aclight::Region& r) {
  const auto& g = r.game_time;
  std::cout << "region " << aclight::format_record_id(r.id) << " \""
            << aclight::cp1252_to_utf8(r.name) << "\" number " << r.number << " version "
            << r.version << "\n"
            << "  land defs   " << r.land_defs.num_block_width << " x "
            << r.land_defs.num_block_length << " blocks, square "
            << aclight::format_float_shortest(r.land_defs.square_length) << ", heights "
            << aclight::format_float_shortest(r.land_defs.land_height_table[0]) << " .. "
            << aclight::format_float_shortest(r.land_defs.land_height_table[255]) << "\n"
            << "  calendar    day " << aclight::format_float_shortest(g.day_length) << " s, "
            << g.days_per_year << " days/year, zero year " << g.zero_year << " "
            << aclight::cp1252_to_utf8(g.year_spec) << ", zero time of year "
            << aclight::format_double_shortest(g.zero_time_of_year) << "\n"
            << "              " << g.times_of_day.size() << " hours, " << g.days_of_the_week.size()
            << " week days, " << g.seasons.size() << " seasons\n"
            << "  parts mask  " << aclight::format_record_id(r.parts_mask) << "\n";
  if (r.sky) {
    std::cout << "  sky         tick " << aclight::format_double_shortest(r.sky->tick_size)
              << " s, light tick " << aclight::format_double_shortest(r.sky->light_tick_size)
              << " s, " << r.sky->day_groups.size() << " day groups\n";
    for (std::size_t i = 0; i < r.sky->day_groups.size(); ++i) {
      const auto& dg = r.sky->day_groups[i];
      std::cout << "    [" << i << "] " << aclight::cp1252_to_utf8(dg.name) << ": "
                << dg.sky_objects.size() << " sky objects, " << dg.sky_times.size()
                << " keyframes\n";
    }
  } else {
    std::cout << "  sky         (none)\n";
  }
  if (r.sound) std::cout << "  sound       " << r.sound->stb_desc.size() << " ambient tables\n";
  if (r.scene) std::cout << "  scene       " << r.scene->scene_types.size() << " scene types\n";
  if (r.terrain) {
    const aclight::TexMerge& m = r.terrain->land_surf.tex_merge;
    std::cout << "  terrain     " << r.terrain->terrain_types.size() << " types; TexMerge "
              << m.base_tex_size << " texels, " << m.corner_terrain_maps.size() << " corner / "
              << m.side_terrain_maps.size() << " side / " << m.road_maps.size() << " road maps, "
              << m.terrain_desc.size() << " terrain textures\n";
  } else {
    std::cout << "  terrain     (none)\n";
  }
  std::cout << "  tail        " << r.tail.size() << " bytes after the decoded parts\n";
}

int run(const Args& a) {
  if (a.encode && a.out.empty()) {
    std::cerr << "aclight: region: --encode needs -o FILE\n";
    return 2;
  }
  auto region = aclight::load_region(a.region, aclight::RegionJsonOptions{a.lenient});
  if (!region) return aclight::cli::fail(region.error());
  if (!a.encode && !a.out.empty()) {
    const std::string text = aclight::region_to_json(*region) + "\n";
    aclight::Status s = aclight::write_file_atomic(
        a.out, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
    if (!s) return aclight::cli::fail(s.error());
    std::cerr << "aclight: wrote " << text.size() << " bytes (region JSON) to " << a.out << "\n";
    return 0;
  }
  if (a.encode) {
    auto bytes = aclight::encode_region(*region);
    aclight::Status s = aclight::write_file_atomic(a.out, bytes);
    if (!s) return aclight::cli::fail(s.error());
    std::cerr << "aclight: wrote " << bytes.size() << " bytes (Region record) to " << a.out << "\n";
    return 0;
  }
  if (a.json) {
    std::cout << aclight::region_to_json(*region) << "\n";
    return 0;
  }
  summary(*region);
  return 0;
}

aclight::cli::CommandRegistrar reg{
    "region", "decoded region: summary, --json, or --encode -o FILE", [](CLI::App& app) {
      auto a = std::make_shared<Args>();
      app.add_option("REGION", a->region, "client_portal.dat, region JSON, or builtin")->required();
      app.add_flag("--json", a->json, "print the whole region as JSON");
      app.add_flag("--encode", a->encode, "write the binary Region record to -o FILE");
      app.add_option("-o,--output", a->out,
                     "write the region JSON (the record with --encode) to FILE");
      aclight::cli::add_lenient_flag(app, a->lenient);
      return aclight::cli::Runner{[a] { return run(*a); }};
    }};

}  // namespace ACLIGHT_FILE_LOCAL
