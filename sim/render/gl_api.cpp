#include "sim/render/gl_api.h"

namespace posebench::sim::render {

bool GlApi::Load(ProcLoader loader, std::string* error) {
#define POSEBENCH_GL_LOAD(type, name)                                        \
  name = reinterpret_cast<type>(loader("gl" #name));                         \
  if (name == nullptr) {                                                     \
    if (error) *error = "OpenGL function gl" #name " is not available";      \
    return false;                                                            \
  }
  POSEBENCH_GL_FUNCTIONS(POSEBENCH_GL_LOAD)
#undef POSEBENCH_GL_LOAD
#define POSEBENCH_GL_LOAD_OPTIONAL(type, name) name = reinterpret_cast<type>(loader("gl" #name));
  POSEBENCH_GL_OPTIONAL_FUNCTIONS(POSEBENCH_GL_LOAD_OPTIONAL)
#undef POSEBENCH_GL_LOAD_OPTIONAL
  return true;
}

}  // namespace posebench::sim::render
