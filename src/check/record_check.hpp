// One record's check (docs/check.md "What is checked"): decode by type, pixels for
// RenderSurfaces, the texture chain for Surfaces, and the round trip. Private to src/check.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "aclight/asset_type.hpp"
#include "aclight/dat_check.hpp"
#include "aclight/result.hpp"
#include "aclight/surface.hpp"
#include "aclight/texture.hpp"

namespace aclight::check {

struct RecordOutcome {
  bool decoded = false;     // the record (and its pixels, texture chain) decoded
  bool round_trip = false;  // and re-encoded to the same bytes
  std::optional<DatCheckIssue> failure;
  std::optional<DatCheckIssue> mismatch;
  std::optional<DatCheckIssue> missing;
};

// A record's bytes as read from the dat; `read` looks up the records it names (a Surface's
// SurfaceTexture and RenderSurface, a RenderSurface's palette). kUnknown records only count as
// read. Never throws for bad bytes.
RecordOutcome check_record(std::uint32_t id, AssetType type, std::span<const std::uint8_t> bytes,
                           const RecordReader& read);

// An issue for `error` at stage `stage`, its offset taken from the message unless given.
DatCheckIssue make_issue(std::uint32_t id, AssetType type, DatCheckStage stage, const Error& error,
                         std::optional<std::uint64_t> offset = std::nullopt);

// The texture parts (texture_check.cpp): a RenderSurface's pixels through its default palette,
// and a Surface's texture chain. They fill out.failure or out.missing.
void check_render_surface_pixels(std::uint32_t id, const RenderSurface& surface,
                                 const RecordReader& read, RecordOutcome& out);
void check_surface_texture_chain(std::uint32_t id, const Surface& surface, const RecordReader& read,
                                 RecordOutcome& out);

}  // namespace aclight::check
