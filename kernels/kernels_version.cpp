// Anchors the kernels library (most kernels are header-only templates).
namespace drum {
const char* kernels_library_name() { return "drum_kernels"; }
}  // namespace drum
