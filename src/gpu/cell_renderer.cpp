// render_interior_cells: env cells from the dats with their baked colours and their static
// objects under retail's hardware-light selection, drawn with the interior program (part of
// aclight_gl; docs/interior.md "Drawing cells").
#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>

#include "aclight/interior_gl.hpp"
#include "aclight/light_slots.hpp"
#include "aclight/record_id.hpp"

namespace aclight {

namespace {

constexpr std::uint32_t kSetupType = 0x02000000u;
constexpr std::uint32_t kGfxObjType = 0x01000000u;

// The vertex arrays one draw points at.
struct DrawData {
  std::vector<Vec3> positions, normals;
  std::vector<Rgba8> baked;
  std::vector<Uv> uvs;
  std::vector<std::uint32_t> indices;
};

struct Frame3 {
  LocalFrame frame;
  Vec3 scale{1.0f, 1.0f, 1.0f};
};

// The lights of the frame: the static list (every light of the drawn cells' objects, in the
// landblock frame, nearest the viewer's cell first) and the dynamic list (the player's light).
struct FrameLights {
  LightList statics = LightList::statics();
  LightList dynamics = LightList::dynamics();

  HardwareLight light_for(const SlotLight& s) const {
    const LightList& list = s.light_class == LightClass::kDynamic ? dynamics : statics;
    for (const ListedLight& l : list.lights()) {
      if (l.id == s.id) return config_hardware_light(l.light);
    }
    return HardwareLight{};  // not reached: the slots hold only listed lights
  }
};

Result<FrameLights> frame_lights(const AssetCache& cache, std::span<const InteriorCell> cells,
                                 const CellViewOptions& options) {
  FrameLights out;
  const Vec3 origin = cells.front().frame.origin;
  const LocalFrame identity;
  std::uint32_t id = 0;
  for (const InteriorCell& cell : cells) {
    for (const StaticObject& object : cell.record.static_objects) {
      if ((object.id & 0xFF000000u) != kSetupType) continue;
      ACLIGHT_TRY_ASSIGN(AssetPtr<Setup> setup, cache.setup(object.id));
      for (const LightInfo& info : setup->lights) {
        // Render::insert_light: the light in the frame the objects are in (the landblock's).
        out.statics.insert(
            id++, convert_to_local(placed_light(info), local_frame(object.frame), identity),
            origin);
      }
    }
  }
  if (options.player_light)
    out.dynamics.insert(kPlayerLightId, player_light(options.player), origin);
  return out;
}

void sequential_indices(DrawData& d) {
  d.indices.resize(d.positions.size());
  std::iota(d.indices.begin(), d.indices.end(), 0u);
}

class FrameBuilder {
 public:
  FrameBuilder(const AssetCache& cache, const CellViewOptions& options, FrameLights lights)
      : cache_(cache), options_(options), lights_(std::move(lights)) {
    switch (options.ambient) {
      case CellViewOptions::Ambient::kRedOnly:
        ambient_ = enclosed_cell_ambient(true);
        break;
      case CellViewOptions::Ambient::kAllChannels:
        ambient_ = enclosed_cell_ambient(false);
        break;
      case CellViewOptions::Ambient::kNone:
        ambient_ = Color8{0, 0, 0, 255};
        break;
    }
    white_.width = white_.height = 1;
    white_.rgba = {255, 255, 255, 255};
  }

  Status add_cell(const InteriorCell& cell, CellFrameStats& stats) {
    // minimize_envcell_lighting: the cell's statics are in its baked colours.
    const SlotActions actions = minimize_envcell_lighting(slots_, lights_.dynamics);
    const HardwareLightingUbo ubo = apply(actions);
    ++stats.cells;
    for (std::size_t i = 0; i < cell.mesh.subsets.size(); ++i) {
      const SurfaceTriangles& s = cell.mesh.subsets[i];
      ACLIGHT_TRY_ASSIGN(AssetPtr<LoadedSurface> surface, cache_.surface(cell.subset_surfaces[i]));
      // DrawMesh with skipNoTexture: env cells draw only Base1Image / Base1ClipMap subsets.
      if (!surface->surface.textured()) {
        ++stats.skipped_untextured;
        continue;
      }
      DrawData& d = data_.emplace_back();
      for (std::size_t k = 0; k < s.positions.size(); ++k) {
        d.positions.push_back(cell.frame.to_parent_point(s.positions[k]));
        d.normals.push_back(cell.frame.to_parent_vector(s.normals[k]));
      }
      d.baked = cell.subset_baked[i];
      d.uvs = s.uvs;
      sequential_indices(d);
      // The static-baked branch of RenderMeshSubset: emissive = the vertex colour, diffuse and
      // ambient the scratch material's 1.0; CSurface luminosity does not apply.
      push(d, D3DMaterial{}, ubo, *surface, s.wrap, /*baked=*/true);
      ++stats.cell_subsets;
    }
    return {};
  }

  Status add_object(const StaticObject& object, CellFrameStats& stats) {
    const std::uint32_t type = object.id & 0xFF000000u;
    Setup setup;
    if (type == kSetupType) {
      ACLIGHT_TRY_ASSIGN(AssetPtr<Setup> s, cache_.setup(object.id));
      setup = *s;
    } else if (type == kGfxObjType) {
      setup = make_simple_setup(object.id);
    } else {
      return Error{ErrorCode::kBadValue, "static object " + format_record_id(object.id) +
                                             " is neither a Setup nor a GfxObj"};
    }
    struct Part {
      AssetPtr<GfxObj> gfxobj;
      PartPlacement place;
    };
    std::vector<Part> parts;
    Vec3 lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
    for (const PartPlacement& p : place_parts(setup, object.frame)) {
      ACLIGHT_TRY_ASSIGN(AssetPtr<GfxObj> g, cache_.gfxobj(p.gfxobj_id));
      for (const Vertex& v : g->vertices) {
        const Vec3 w = part_point(p, v.position);
        lo = Vec3{std::min(lo.x, w.x), std::min(lo.y, w.y), std::min(lo.z, w.z)};
        hi = Vec3{std::max(hi.x, w.x), std::max(hi.y, w.y), std::max(hi.z, w.z)};
      }
      parts.push_back(Part{std::move(g), p});
    }
    if (parts.empty()) return {};
    // The object's bounding sphere: the Setup's sorting sphere when it has one, else the box of
    // the placed vertices [inferred: which sphere minimize_object_lighting tests].
    Vec3 centre{(lo.x + hi.x) / 2, (lo.y + hi.y) / 2, (lo.z + hi.z) / 2};
    float radius = 0.5f * std::sqrt((hi.x - lo.x) * (hi.x - lo.x) + (hi.y - lo.y) * (hi.y - lo.y) +
                                    (hi.z - lo.z) * (hi.z - lo.z));
    if (setup.sorting_sphere.radius > 0.0f) {
      centre = local_to_global(object.frame, setup.sorting_sphere.center);
      radius = setup.sorting_sphere.radius;
    }
    const SlotActions actions =
        minimize_object_lighting(slots_, lights_.dynamics, lights_.statics, centre, radius);
    const HardwareLightingUbo ubo = apply(actions);
    ++stats.objects;
    for (const Part& part : parts) {
      const TriangleMesh mesh = triangulate(*part.gfxobj);
      for (const SurfaceTriangles& s : mesh.subsets) {
        const std::uint32_t did = part.gfxobj->surfaces[static_cast<std::size_t>(s.surface_index)];
        ACLIGHT_TRY_ASSIGN(AssetPtr<LoadedSurface> surface, cache_.surface(did));
        DrawData& d = data_.emplace_back();
        for (std::size_t k = 0; k < s.positions.size(); ++k) {
          d.positions.push_back(part_point(part.place, s.positions[k]));
          d.normals.push_back(rotate_vector(part.place.world.orientation, s.normals[k]));
        }
        d.uvs = s.uvs;
        sequential_indices(d);
        const Surface& rec = surface->surface;
        const float translucency = (rec.type & kSurfaceTranslucent) != 0 ? rec.translucency : 0.0f;
        const float luminosity = rec.luminosity > 0.0f ? rec.luminosity : 0.0f;
        push(d, object_material(luminosity, translucency), ubo, *surface, s.wrap, false);
        ++stats.object_subsets;
      }
    }
    return {};
  }

  // Opaque draws first, then the blended ones in the order they came (alpha deferral).
  std::vector<InteriorDraw> draws() const {
    std::vector<InteriorDraw> out;
    for (const InteriorDraw& d : draws_) {
      if (!d.surface.blend) out.push_back(d);
    }
    for (const InteriorDraw& d : draws_) {
      if (d.surface.blend) out.push_back(d);
    }
    return out;
  }

  std::size_t static_lights() const { return lights_.statics.lights().size(); }

 private:
  static Vec3 part_point(const PartPlacement& p, Vec3 v) {
    return local_to_global(p.world, Vec3{v.x * p.scale.x, v.y * p.scale.y, v.z * p.scale.z});
  }

  HardwareLightingUbo apply(const SlotActions& actions) {
    device_.apply(slots_, actions, [this](const SlotLight& s) { return lights_.light_for(s); });
    return HardwareLightingUbo::build(device_.state(ambient_));
  }

  void push(const DrawData& d, const D3DMaterial& material, const HardwareLightingUbo& ubo,
            const LoadedSurface& surface, bool wrap, bool baked) {
    InteriorDraw draw;
    draw.positions = d.positions;
    draw.normals = d.normals;
    if (baked) draw.baked = d.baked;
    draw.indices = d.indices;
    draw.material = material;
    draw.lights = ubo;
    draw.texture = options_.textures || !surface.textured ? &surface.image : &white_;
    draw.uvs = d.uvs;
    draw.wrap = wrap;
    draw.surface = surface_render_state(surface);
    draw.cull_back_faces = true;
    draws_.push_back(draw);
  }

  const AssetCache& cache_;
  const CellViewOptions& options_;
  FrameLights lights_;
  Color8 ambient_;
  RgbaImage white_;
  HardwareLightSlots slots_;
  HardwareLightDevice device_;
  std::deque<DrawData> data_;  // stable addresses for the draws' spans
  std::vector<InteriorDraw> draws_;
};

}  // namespace

Result<RgbaImage> render_interior_cells(GlContext& context, const AssetCache& cache,
                                        std::span<const InteriorCell> cells, const Camera& camera,
                                        int width, int height, const CellViewOptions& options,
                                        CellFrameStats* stats) {
  if (cells.empty()) return Error{ErrorCode::kBadValue, "no cells to draw"};
  ACLIGHT_TRY_ASSIGN(FrameLights lights, frame_lights(cache, cells, options));
  CellFrameStats st;
  FrameBuilder frame(cache, options, std::move(lights));
  for (const InteriorCell& cell : cells) ACLIGHT_TRY(frame.add_cell(cell, st));
  if (options.objects) {
    for (const InteriorCell& cell : cells) {
      for (const StaticObject& object : cell.record.static_objects) {
        ACLIGHT_TRY(frame.add_object(object, st));
      }
    }
  }
  st.static_lights = frame.static_lights();
  if (stats != nullptr) *stats = st;
  const std::vector<InteriorDraw> draws = frame.draws();
  return render_interior(context, draws, camera, width, height, options.clear);
}

}  // namespace aclight
