// A neighbour loop's candidates in chunks: the one two-pass loop of the rates' fluid and wall neighbours
// (solver/Rates.H).
#pragma once
#include "core/Math.H"
#include "core/Qualifiers.H"

namespace sph {

// Calls visit(sorted) for each candidate sorted = begin + part, begin + part + parts, ... < end that inside(sorted)
// admits, in that order, leaving out the candidate `skip` (a particle itself; -1: none), in chunks of `chunk`
// (2 .. 32) candidates and two passes: find those inside, then visit them. The threads of a GPU warp then run the
// visit together about as often as the one of them with the most hits, instead of at nearly every candidate (any
// thread's hit holds the warp there), while only about a quarter of the candidates are inside. The candidates
// inside are bits of a mask, not a list: a list indexed by a counter lives in the GPU thread's local memory, the
// mask in one register. The visits' order, and so every sum's, is that of the plain loop over the candidates.
template <class Inside, class Visit>
SPH_HD SPH_INLINE void forEachInsideChunked(int begin, int end, int part, int parts, int chunk, int skip,
                                            const Inside& inside, const Visit& visit) {
    const int span = chunk * parts;
    for (int first = begin + part; first < end; first += span) {
        const int last = end - first > span ? first + span : end;
        unsigned mask = 0, bit = 1;
        for (int sorted = first; sorted < last; sorted += parts, bit <<= 1)
            if (inside(sorted)) mask |= bit;
        // The skipped candidate is cleared once a chunk, not tested at every candidate.
        if (skip >= first && skip < last && (skip - first) % parts == 0) mask &= ~(1u << ((skip - first) / parts));
        for (; mask != 0; mask &= mask - 1) visit(first + parts * lowestSetBit(mask));
    }
}

} // namespace sph
