#pragma once
namespace io {
// `git describe --always --dirty` of the source tree at the last build (read at run time from
// <build>/generated/code_version.txt beside the binary's bin/; "unknown" without it).
const char* code_version();
}  // namespace io
