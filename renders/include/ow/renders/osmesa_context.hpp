#pragma once
// Off-screen OpenGL context from Mesa's OSMesa, loaded with dlopen at run time, so a binary built
// here still runs (everything but rendering) on a machine without libOSMesa.

#include <string>
#include <vector>

namespace ow::renders {

/// Environment variable that overrides the OSMesa library name or path ("libOSMesa.so.8").
inline constexpr const char* kOsMesaLibraryEnv = "OWCOMM_OSMESA_LIBRARY";

/// Library name or path that OsMesaContext will dlopen: $OWCOMM_OSMESA_LIBRARY or libOSMesa.so.8.
std::string osmesaLibraryName();

/// An OSMesa RGBA context (24-bit depth, 8-bit stencil) with a small client colour buffer.
/// MuJoCo renders into its own framebuffer object inside this context (mjFB_OFFSCREEN), so the
/// client buffer size does not limit the render resolution.
class OsMesaContext {
 public:
  /// Loads libOSMesa with RTLD_GLOBAL (MuJoCo's GL loader then finds OSMesaGetProcAddress in the
  /// global namespace), creates the context and makes it current; throws RenderError naming the
  /// Debian package libosmesa6 when the library cannot be loaded.
  OsMesaContext();
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  /// Makes this context current on the calling thread; throws RenderError on failure.
  void makeCurrent();

  /// Leaves the calling thread without a current context, so another thread may make this one
  /// current (a context is current on at most one thread).
  void release() noexcept;

  /// GL_RENDERER string of the context (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  std::string renderer() const { return renderer_; }

 private:
  void* library_ = nullptr;  // dlopen handle, kept open for the process lifetime (see .cpp)
  void* context_ = nullptr;  // OSMesaContext
  void* make_current_ = nullptr;
  void* destroy_ = nullptr;
  std::vector<unsigned char> buffer_;  // client colour buffer, RGBA
  std::string renderer_;
};

}  // namespace ow::renders
