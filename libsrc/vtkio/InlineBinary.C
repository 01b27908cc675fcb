#include "vtkio/InlineBinary.H"

#include "core/FatalError.H"

#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

namespace sph {

namespace {

constexpr std::size_t blockBytes = 32768;   // VTK's own block size

// Base64 of a byte stream handed over in pieces: whole groups of 3 bytes go out as they come, the rest waits for the
// next piece; finish() pads the last group.
class Base64 {
public:
    explicit Base64(std::ostream& out) : out_(out) {}
    void put(const unsigned char* data, std::size_t n) {
        std::size_t i = 0;
        while (held_ > 0 && i < n) {
            pending_[held_++] = data[i++];
            if (held_ == 3) {
                char text[4];
                group(pending_, 3, text);
                out_.write(text, 4);
                held_ = 0;
            }
        }
        const std::size_t groups = (n - i) / 3;
        text_.resize(groups * 4);
        for (std::size_t g = 0; g < groups; ++g) group(data + i + 3 * g, 3, &text_[4 * g]);
        out_.write(text_.data(), static_cast<std::streamsize>(text_.size()));
        for (i += 3 * groups; i < n; ++i) pending_[held_++] = data[i];
    }
    void finish() {
        if (held_ > 0) {
            char text[4];
            group(pending_, held_, text);
            out_.write(text, 4);
        }
        held_ = 0;
    }

private:
    // n (1 to 3) bytes as 4 characters, '=' for the missing ones.
    static void group(const unsigned char* g, std::size_t n, char* text) {
        static const char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        const unsigned v = (unsigned(g[0]) << 16) | (n > 1 ? unsigned(g[1]) << 8 : 0u) | (n > 2 ? unsigned(g[2]) : 0u);
        text[0] = alphabet[(v >> 18) & 63];
        text[1] = alphabet[(v >> 12) & 63];
        text[2] = n > 1 ? alphabet[(v >> 6) & 63] : '=';
        text[3] = n > 2 ? alphabet[v & 63] : '=';
    }

    std::ostream& out_;
    std::vector<char> text_;
    unsigned char pending_[3] = {0, 0, 0};
    std::size_t held_ = 0;
};

} // namespace

void writeInlineCompressed(std::ostream& out, const void* data, std::size_t bytes, int level, int threads) {
    const auto* source = static_cast<const unsigned char*>(data);
    const std::size_t blocks = (bytes + blockBytes - 1) / blockBytes;
    std::vector<std::vector<unsigned char>> compressed(blocks);
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    // Each thread compresses into its own scratch of the worst case and keeps the block's exact bytes: blocks of the
    // worst case's capacity would hold as much as the array itself (a lattice compresses ten times).
    auto work = [&] {
        std::vector<unsigned char> scratch(compressBound(static_cast<uLong>(blockBytes)));
        for (std::size_t b = next++; b < blocks && !failed; b = next++) {
            const std::size_t size = std::min(blockBytes, bytes - b * blockBytes);
            uLongf length = static_cast<uLongf>(scratch.size());
            if (compress2(scratch.data(), &length, source + b * blockBytes, static_cast<uLong>(size), level) != Z_OK)
                failed = true;
            else
                compressed[b].assign(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(length));
        }
    };
    const int team = static_cast<int>(std::min<std::size_t>(std::max(1, threads), blocks));
    std::vector<std::thread> helpers;
    for (int t = 1; t < team; ++t) helpers.emplace_back(work);
    work();
    for (std::thread& t : helpers) t.join();
    if (failed) throw FatalError("zlib could not compress a block of " + std::to_string(bytes) + " bytes");

    // The header: UInt32 words, as header_type="UInt32" declares.
    std::vector<std::uint32_t> header(3 + blocks);
    header[0] = static_cast<std::uint32_t>(blocks);
    header[1] = static_cast<std::uint32_t>(blockBytes);
    header[2] = static_cast<std::uint32_t>(bytes % blockBytes);
    for (std::size_t b = 0; b < blocks; ++b) header[3 + b] = static_cast<std::uint32_t>(compressed[b].size());
    Base64 headerText(out);
    headerText.put(reinterpret_cast<const unsigned char*>(header.data()), header.size() * sizeof(std::uint32_t));
    headerText.finish();
    Base64 body(out);
    for (const std::vector<unsigned char>& block : compressed) body.put(block.data(), block.size());
    body.finish();
}

} // namespace sph
