#pragma once
// libOSMesa is opened on the first picture, not when a program starts.
// Loading it (with llvmpipe's LLVM) was ~50 ms of symbol relocation in every
// nodsim process, also those that draw nothing (`--help`, runs without
// snapshots), and in a sweep it held up the first run. The GL and OSMesa
// functions render/ calls are defined in osmesa_library.cpp and forward to
// the library once it is open.

namespace render {

// Opens libOSMesa once (thread-safe; later calls return at once). Throws
// std::runtime_error naming the library and dlerror()'s reason when it
// cannot be opened or lacks a function render/ calls.
void load_osmesa();

}  // namespace render
