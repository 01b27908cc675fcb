// VTK XML's inline compressed binary data (format="binary" with compressor="vtkZLibDataCompressor", header_type
// UInt32), written without VTK: an array's bytes in blocks of 32 KiB, each compressed by zlib on its own, so that the
// blocks of one array compress side by side on several threads. VTK's writer compresses them one after the other on
// one thread, which made a time directory take longer than the steps between two writes on a GPU (NOTES "Time
// directories side by side"). What a DataArray element holds: base64 of the header (block count, block size, the
// last block's size when partial, each block's compressed size), then base64 of the compressed blocks.
#pragma once
#include <cstddef>
#include <ostream>

namespace sph {

// Writes the element content for `bytes` bytes at `data`, compressed at zlib `level`, on up to `threads` threads.
// Throws FatalError on a zlib failure; the stream's state is the caller's to check.
void writeInlineCompressed(std::ostream& out, const void* data, std::size_t bytes, int level, int threads);

} // namespace sph
