// GL errors as they happen: with RAD_GL_DEBUG=1 in the environment (the tests set it), every
// context the shells create reports each OpenGL error through KHR_debug and aborts the program
// with the message, so a test that triggers any GL error fails on the spot.
#pragma once

namespace rad {

// Installs the debug callback on the current context when RAD_GL_DEBUG is set (or `force`).
// Returns whether it is installed.
bool enableGlDebugOutput(bool force = false);

} // namespace rad
