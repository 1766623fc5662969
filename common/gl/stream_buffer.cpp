#include "gl/stream_buffer.h"

namespace rad {

StreamBuffer::StreamBuffer() {
    glGenBuffers(1, &buffer_);
}

StreamBuffer::~StreamBuffer() {
    glDeleteBuffers(1, &buffer_);
}

void StreamBuffer::upload(GLenum target, const void* data, size_t bytes) {
    glBindBuffer(target, buffer_);
    if (bytes > capacity_ || capacity_ == 0) {
        capacity_ = bytes + bytes / 2 + 64; // room to grow a little before the next storage
        glBufferData(target, GLsizeiptr(capacity_), nullptr, GL_STREAM_DRAW);
    }
    if (bytes > 0) glBufferSubData(target, 0, GLsizeiptr(bytes), data);
}

} // namespace rad
