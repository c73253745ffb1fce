// The one source of the aclight_shared target (cmake/Package.cmake): libaclight.so is the static
// core linked whole, and CMake needs a source file to make a library from.
namespace aclight::detail {
[[gnu::visibility("hidden")]] int shared_library_marker = 1;
}  // namespace aclight::detail
