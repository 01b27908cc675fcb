// Test helper: takes most of the device memory so that an engine's allocation fails on purpose.
#pragma once
#include <cstddef>
#include <vector>

namespace sphtest {
// Allocates device memory until less than leaveFree bytes remain; returns the blocks.
std::vector<void*> hogDeviceMemory(std::size_t leaveFree);
void releaseDeviceMemory(std::vector<void*>& blocks);
}
