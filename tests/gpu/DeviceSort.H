// Test helper: the CUDA backend's sort by key on the device, for a comparison with the host's.
#pragma once
#include <vector>

namespace sphtest {
struct SortResult {
    std::vector<int> order, cellStart;
};
SortResult deviceSortByKey(const std::vector<int>& key, int nKeys);
SortResult hostSortByKey(const std::vector<int>& key, int nKeys);
}
