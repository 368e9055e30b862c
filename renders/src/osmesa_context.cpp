#include "ow/renders/osmesa_context.hpp"

#include <dlfcn.h>

#include <cstdlib>

#include "ow/renders/render_error.hpp"

namespace ow::renders {
namespace {

// values from GL/gl.h and GL/osmesa.h, so building needs no OSMesa headers
constexpr unsigned kGlRgba = 0x1908;          // GL_RGBA == OSMESA_RGBA
constexpr unsigned kGlUnsignedByte = 0x1401;  // GL_UNSIGNED_BYTE
constexpr unsigned kGlRenderer = 0x1F01;      // GL_RENDERER
constexpr int kBufferSide = 16;               // client buffer (px); MuJoCo draws into its FBO

using CreateContextExt = void* (*)(unsigned format, int depth, int stencil, int accum, void* share);
using MakeCurrent = unsigned char (*)(void* ctx, void* buffer, unsigned type, int width,
                                      int height);
using DestroyContext = void (*)(void* ctx);
using GetProcAddress = void* (*)(const char* name);
using GetString = const unsigned char* (*)(unsigned name);

std::string missing(const std::string& lib, const std::string& why) {
  return "rendering needs OSMesa (Debian package libosmesa6): cannot load '" + lib + "': " + why +
         " (set " + kOsMesaLibraryEnv + " to the library path if it is installed elsewhere)";
}

}  // namespace

std::string osmesaLibraryName() {
  const char* env = std::getenv(kOsMesaLibraryEnv);
  return (env != nullptr && env[0] != '\0') ? std::string(env) : std::string("libOSMesa.so.8");
}

OsMesaContext::OsMesaContext() : buffer_(4 * kBufferSide * kBufferSide, 0) {
  // load with RTLD_GLOBAL: MuJoCo 2.2's GL loader looks OSMesaGetProcAddress up in the process,
  // and its fallback dlopen("libOSMesa.so") would need the -dev package (docs/rendering.md).
  // The handle is never closed: MuJoCo keeps the GL function pointers.
  const std::string lib = osmesaLibraryName();
  library_ = dlopen(lib.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (library_ == nullptr) {
    const char* err = dlerror();
    throw RenderError(missing(lib, err != nullptr ? err : "dlopen failed"));
  }
  auto create = reinterpret_cast<CreateContextExt>(dlsym(library_, "OSMesaCreateContextExt"));
  make_current_ = dlsym(library_, "OSMesaMakeCurrent");
  destroy_ = dlsym(library_, "OSMesaDestroyContext");
  auto get_proc = reinterpret_cast<GetProcAddress>(dlsym(library_, "OSMesaGetProcAddress"));
  if (create == nullptr || make_current_ == nullptr || destroy_ == nullptr || get_proc == nullptr) {
    throw RenderError(missing(lib, "it lacks OSMesaCreateContextExt/MakeCurrent/GetProcAddress"));
  }

  // RGBA, 24-bit depth, 8-bit stencil, no accumulation buffer
  context_ = create(kGlRgba, 24, 8, 0, nullptr);
  if (context_ == nullptr) {
    throw RenderError("OSMesaCreateContextExt(RGBA, 24, 8, 0) failed in '" + lib + "'");
  }
  makeCurrent();

  auto get_string = reinterpret_cast<GetString>(get_proc("glGetString"));
  const unsigned char* name = get_string != nullptr ? get_string(kGlRenderer) : nullptr;
  renderer_ = name != nullptr ? reinterpret_cast<const char*>(name) : "unknown";
}

OsMesaContext::~OsMesaContext() {
  if (context_ != nullptr) reinterpret_cast<DestroyContext>(destroy_)(context_);
}

void OsMesaContext::release() noexcept {
  // OSMesaMakeCurrent(NULL, NULL, …) unbinds the calling thread's context
  auto make = reinterpret_cast<MakeCurrent>(make_current_);
  make(nullptr, nullptr, 0, 0, 0);
}

void OsMesaContext::makeCurrent() {
  auto make = reinterpret_cast<MakeCurrent>(make_current_);
  if (make(context_, buffer_.data(), kGlUnsignedByte, kBufferSide, kBufferSide) == 0) {
    throw RenderError("OSMesaMakeCurrent failed");
  }
}

}  // namespace ow::renders
