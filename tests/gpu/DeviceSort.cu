#include "DeviceSort.H"
#include "backends/CudaBackend.cuh"
#include "backends/HostBackend.H"

namespace sphtest {

SortResult deviceSortByKey(const std::vector<int>& key, int nKeys) {
    using B = sph::CudaBackend;
    B::Array<int> deviceKey, order, cellStart;
    B::SortScratch scratch;
    B::upload(deviceKey, key);
    B::sortByKey(static_cast<int>(key.size()), nKeys, deviceKey.data(), order, cellStart, scratch);
    SortResult r;
    B::download(order, r.order);
    B::download(cellStart, r.cellStart);
    return r;
}

SortResult hostSortByKey(const std::vector<int>& key, int nKeys) {
    sph::HostBackend::Array<int> order, cellStart;
    sph::HostBackend::sortByKey(static_cast<int>(key.size()), nKeys, key.data(), order, cellStart);
    SortResult r;
    r.order.assign(order.data(), order.data() + order.size());
    r.cellStart.assign(cellStart.data(), cellStart.data() + cellStart.size());
    return r;
}

} // namespace sphtest
