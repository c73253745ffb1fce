// `aclight view REGION [--portal P.dat] [--cell C.dat] [--port N]` (issue 14, docs/view.md): the
// interactive page and its endpoints on 127.0.0.1. /frame is render_frame (the pixels `render`
// writes), /sky the `sky --json` object, /curves the `curves` plot, / the page (web/view.html,
// embedded). Connections are served by a few threads; every GL frame runs on one worker thread
// that owns the one GL context, one request at a time.
#ifdef ACLIGHT_HAVE_GL

#include <httplib.h>
#include <pthread.h>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "aclight/load_region.hpp"
#include "command.hpp"
#include "curves.hpp"
#include "moment.hpp"
#include "sky_json.hpp"
#include "view_png.hpp"
#include "view_query.hpp"
#include "view_worker.hpp"

namespace aclight::embedded {
extern const unsigned char view_html[];
extern const std::size_t view_html_size;
}  // namespace aclight::embedded

namespace aclight::cli {
inline namespace ACLIGHT_FILE_LOCAL {

struct ViewArgs {
  ViewSources sources;  // REGION, --portal, --cell
  bool lenient = false;
  int port = 8642;
};

Query query_of(const httplib::Request& req) {
  return Query(req.params.begin(), req.params.end());
}

void send_error(httplib::Response& res, int status, const Error& e) {
  res.status = status;
  res.set_content(e.message + "\n", "text/plain; charset=utf-8");
}

// 400 for what the request asked (a bad parameter, a block not in the dat), 500 for the GL side.
int status_of(const Error& e) {
  return e.code == ErrorCode::kGl ? 500 : 400;
}

// The world-space box of each terrain's default scene (all blocks at full detail), which the
// page's orbit camera turns around: {"builtin": {"min": [x, y, z], "max": [x, y, z]}, ...}.
nlohmann::ordered_json scene_bounds_json(const Region& region, const ViewSources& sources) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  const std::vector<std::pair<std::string, std::string>> terrains = {
      {"builtin", "builtin"}, {"flat", "flat"}, {"cell", sources.cell}};
  for (const auto& [name, terrain] : terrains) {
    if (terrain.empty()) continue;
    TerrainArgs args;
    args.terrain = terrain;
    args.lod = "full";
    auto scene = load_terrain_scene(region, args);
    if (!scene) continue;  // /frame reports the same error when the terrain is asked for
    const Bounds3& b = scene->bounds;
    out[name] = {{"min",
                  {json_float(b.min.x + scene->origin_x), json_float(b.min.y + scene->origin_y),
                   json_float(b.min.z)}},
                 {"max",
                  {json_float(b.max.x + scene->origin_x), json_float(b.max.y + scene->origin_y),
                   json_float(b.max.z)}}};
  }
  return out;
}

nlohmann::ordered_json region_json(const Region& region, const ViewArgs& a,
                                   const nlohmann::ordered_json& scenes) {
  nlohmann::ordered_json j;
  j["name"] = region.name;
  nlohmann::ordered_json groups = nlohmann::ordered_json::array();
  if (region.sky) {
    for (const DayGroup& g : region.sky->day_groups) groups.push_back(g.name);
  }
  j["day_groups"] = std::move(groups);
  nlohmann::ordered_json models = nlohmann::ordered_json::array();
  for (std::string_view n : lighting_model_names()) models.push_back(std::string(n));
  j["models"] = std::move(models);
  j["terrains"] = a.sources.cell.empty()
                      ? nlohmann::ordered_json::array({"builtin", "flat"})
                      : nlohmann::ordered_json::array({"builtin", "flat", "cell"});
  j["scenes"] = scenes;
  j["day_length"] = region.game_time.day_length;
  j["zero_time_of_year"] = region.game_time.zero_time_of_year;
  nlohmann::ordered_json hours = nlohmann::ordered_json::array();
  for (const TimeOfDay& h : region.game_time.times_of_day)
    hours.push_back(
        {{"start", json_float(h.start)}, {"is_night", h.is_night != 0}, {"name", h.name}});
  j["times_of_day"] = std::move(hours);
  j["portal"] = a.sources.portal;
  j["cell"] = a.sources.cell;
  return j;
}

int run(const ViewArgs& a) {
  if (a.port < 0 || a.port > 65535) return fail_usage("--port: 0..65535");
  auto loaded = load_region(a.sources.region, RegionJsonOptions{a.lenient});
  if (!loaded) return fail(loaded.error());
  const Region region = std::move(loaded).value();
  const nlohmann::ordered_json scenes = scene_bounds_json(region, a.sources);

  // SIGINT and SIGTERM are taken by one thread (sigwait) that stops the server; every other
  // thread, created after this, has them blocked.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  GlWorker worker;
  httplib::Server server;
  // Bounds: 4 connection threads, request bodies of at most 4 KiB (the endpoints take GETs;
  // request lines and headers are capped at 8 KiB by the library), idle connections dropped.
  server.new_task_queue = [] { return new httplib::ThreadPool(4); };
  server.set_payload_max_length(4096);
  server.set_keep_alive_max_count(100);
  server.set_read_timeout(5, 0);
  server.set_write_timeout(10, 0);

  server.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(reinterpret_cast<const char*>(embedded::view_html), embedded::view_html_size,
                    "text/html; charset=utf-8");
  });
  server.Get("/region", [&](const httplib::Request&, httplib::Response& res) {
    res.set_content(region_json(region, a, scenes).dump(2) + "\n", "application/json");
  });
  server.Get("/sky", [&](const httplib::Request& req, httplib::Response& res) {
    auto moment = sky_moment(query_of(req));
    if (!moment) return send_error(res, 400, moment.error());
    auto snap = snapshot_at(region, *moment);
    if (!snap) return send_error(res, 400, snap.error());
    res.set_header("Cache-Control", "no-store");
    res.set_content(
        snapshot_json(*snap, moment->server_seconds.has_value(), snap->t, {}).dump(2) + "\n",
        "application/json");
  });
  server.Get("/curves", [&](const httplib::Request& req, httplib::Response& res) {
    auto q = curves_query(query_of(req));
    if (!q) return send_error(res, 400, q.error());
    auto png = curves_png(region, q->base, q->width);
    if (!png) return send_error(res, 400, png.error());
    res.set_header("Cache-Control", "no-store");
    res.set_content(reinterpret_cast<const char*>(png->bytes.data()), png->bytes.size(),
                    "image/png");
  });
  server.Get("/frame", [&](const httplib::Request& req, httplib::Response& res) {
    auto params = frame_params(query_of(req), a.sources);
    if (!params) return send_error(res, 400, params.error());
    auto png = worker.run([&](FrameSession& session) -> Result<std::vector<std::uint8_t>> {
      ACLIGHT_TRY_ASSIGN(RgbaImage image, render_frame(region, *params, session));
      return encode_png_fast(image);
    });
    if (!png)
      return send_error(res, 503, Error{ErrorCode::kUnsupported, "busy: too many frames queued"});
    if (!*png) return send_error(res, status_of(png->error()), png->error());
    res.set_header("Cache-Control", "no-store");
    res.set_content(reinterpret_cast<const char*>((*png)->data()), (*png)->size(), "image/png");
  });
  server.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        std::string what = "internal error";
        try {
          if (ep) std::rethrow_exception(ep);
        } catch (const std::exception& e) {
          what = e.what();
        } catch (...) {
        }
        res.status = 500;
        res.set_content(what + "\n", "text/plain; charset=utf-8");
      });

  int port = a.port;
  if (port == 0) {
    port = server.bind_to_any_port("127.0.0.1");
    if (port < 0) return fail("cannot bind a port on 127.0.0.1");
  } else if (!server.bind_to_port("127.0.0.1", port)) {
    return fail("cannot listen on 127.0.0.1:" + std::to_string(port));
  }
  std::thread stopper([&] {
    int sig = 0;
    sigwait(&stop_signals, &sig);
    server.stop();
  });
  std::cerr << "aclight view: serving " << region.name << " on http://127.0.0.1:" << port
            << "/ (Ctrl-C stops)" << std::endl;
  const bool ok = server.listen_after_bind();
  // listen_after_bind returned: either a signal stopped it, or listening failed; wake the
  // stopper in the second case.
  if (!ok) pthread_kill(stopper.native_handle(), SIGTERM);
  stopper.join();
  worker.stop();
  std::cerr << "aclight view: stopped" << std::endl;
  return ok ? 0 : 1;
}

CommandRegistrar reg{
    "view", "serve the interactive page (time slider, exact frames) on 127.0.0.1",
    [](CLI::App& app) -> Runner {
      auto a = std::make_shared<ViewArgs>();
      app.add_option("REGION", a->sources.region, "client_portal.dat, region JSON, or builtin")
          ->required();
      add_lenient_flag(app, a->lenient);
      app.add_option("--portal", a->sources.portal,
                     "client_portal.dat: the sky pass, static objects and terrain textures of "
                     "/frame, as render --portal");
      app.add_option("--cell", a->sources.cell,
                     "client_cell_1.dat: the page's terrain=cell source");
      app.add_option("--port", a->port, "TCP port on 127.0.0.1; 0 picks a free one")
          ->capture_default_str();
      return [a] { return run(*a); };
    }};

}  // namespace ACLIGHT_FILE_LOCAL
}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
