// Seeded random damage to a dictionary's text, for the fuzz test of the readers (testDictionaryFuzz.C):
// what a slip in an editor, a bad merge or a tool writing the wrong bytes does to a file. One mutation
// at a time, each described well enough to reproduce it by hand.
#pragma once
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace sphtest {

struct Mutation {
    enum Kind {
        deleteSpan,        // a random run of characters removed
        strayPunctuation,  // one of { } ; ( ) inserted
        replaceNumber,     // a number replaced by 1e308, 1e400, 1e-400, its negative, nan, inf or -0
        truncate,          // the text cut off at a random point
        insertBytes,       // bytes 0x80-0xFF or NUL inserted
        duplicateLine,
        swapTokens,        // two tokens outside comments exchanged
        secondWord         // `key value;` made `key word value;` or `key value word;`
    } kind;
    static constexpr int kindCount = secondWord + 1;
    std::string text;         // the damaged dictionary
    std::string description;  // e.g. "secondWord at line 14: 'application sphSolve latestTime;'"
    std::string keyword;      // secondWord only: the entry that now holds two values
};

class DictionaryMutator {
public:
    // The sequence depends only on the text and the seed (std::mt19937's output is fixed by the standard,
    // and the ranges are taken from it by hand because the standard distributions are not).
    DictionaryMutator(std::string text, std::uint32_t seed);

    Mutation next();

private:
    // A token outside comments, by its place in the text; `kind` is 'w' (word), 'n' (number),
    // 's' (quoted string) or 'p' (one of { } ( ) ;).
    struct Span {
        std::size_t begin, size;
        char kind;
    };
    std::size_t pick(std::size_t n) { return rng_() % n; }  // 0 .. n-1; n > 0
    int lineAt(std::size_t offset) const;
    std::string tokenText(const Span& s) const { return text_.substr(s.begin, s.size); }
    std::vector<std::size_t> spansOfKind(char kind) const;
    // The entries `key value;`: the index of each key in spans_.
    std::vector<std::size_t> singleValueEntries() const;

    std::string text_;
    std::mt19937 rng_;
    std::vector<Span> spans_;
};

// Text as a description or a test's output shows it: newlines as \n, other control characters and
// bytes above 0x7E as \xNN, so what a mutation inserted can be read and typed again.
std::string escaped(const std::string& s);

} // namespace sphtest
