// A buffer object rewritten again and again (the display's per-frame indices, a hemicube row's
// triangles): its storage grows when the data no longer fits and is otherwise reused, because a
// new storage for every upload costs llvmpipe fresh memory pages each time. Needs a current
// OpenGL 3.3 context for its whole life.
#pragma once

#include "gl/gl.h"

#include <cstddef>

namespace rad {

class StreamBuffer {
  public:
    StreamBuffer();
    ~StreamBuffer();
    StreamBuffer(const StreamBuffer&) = delete;
    StreamBuffer& operator=(const StreamBuffer&) = delete;

    // Binds it to `target` and writes `bytes` bytes at its start (leaves it bound there).
    void upload(GLenum target, const void* data, size_t bytes);
    GLuint id() const { return buffer_; }

  private:
    GLuint buffer_ = 0;
    size_t capacity_ = 0;
};

} // namespace rad
