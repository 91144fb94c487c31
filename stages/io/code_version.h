#pragma once
namespace io {
// `git describe --always --dirty` of the source tree at build time.
const char* code_version();
}  // namespace io
