// OpenFOAM-syntax dictionaries: a FoamFile header, `key value;` entries, sub-dictionaries in braces,
// lists in parentheses, // and /* */ comments, in UTF-8 text. Every accessor that fails throws FatalError
// naming the file, the line and the keyword; an unknown keyword is rejected with the list of valid ones,
// so a typo is never silently ignored. The parser itself rejects what no reader could take: bytes that
// are not UTF-8 text, control characters, numbers beyond a double's range, and a FoamFile header with
// unknown keywords, more than one value to an entry or a format other than ascii.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sph {

// One token of an entry's value: a word, a number (kept as written), a quoted string, or a list.
struct Token {
    enum Kind { Word, Number, String, List } kind = Word;
    std::string text;            // Word/Number/String: as written (String without quotes)
    std::vector<Token> items;    // List: the items between ( )
    int line = 0;
};

class Dictionary {
public:
    // Parse a file; a missing or unreadable file, or a syntax error, throws FatalError naming it.
    static Dictionary readFile(const std::string& path);
    // Parse text; fileName is only used in messages.
    static Dictionary parse(const std::string& text, const std::string& fileName);

    const std::string& fileName() const { return fileName_; }
    int line() const { return line_; }  // line where this (sub-)dictionary opens (1 for a file)

    bool found(const std::string& key) const;
    bool isDict(const std::string& key) const;
    std::vector<std::string> keys() const;  // in file order, without FoamFile
    int lineOf(const std::string& key) const;

    // Typed getters: missing key or wrong type -> FatalError "file:line: keyword 'key' ...".
    double scalar(const std::string& key) const;
    double scalar(const std::string& key, double fallback) const;
    double positiveScalar(const std::string& key) const;  // > 0, else error
    long integer(const std::string& key) const;
    long integer(const std::string& key, long fallback) const;
    std::string word(const std::string& key) const;
    // A word that must be one of `valid`; error text: "expected a, b or c".
    std::string word(const std::string& key, const std::vector<std::string>& valid) const;
    std::string word(const std::string& key, const std::vector<std::string>& valid,
                     const std::string& fallback) const;
    bool boolean(const std::string& key, bool fallback) const;  // yes/no/true/false/on/off
    std::vector<double> scalarList(const std::string& key) const;          // ( 1 2 3 )
    std::vector<double> vector(const std::string& key, int size) const;     // list of exactly `size` numbers
    // ( (x y) (x y) ... ): a list of lists of exactly `size` numbers each; a bad item is named with its own line.
    std::vector<std::vector<double>> vectorList(const std::string& key, int size) const;
    std::vector<std::string> wordList(const std::string& key) const;       // ( a b c )
    const Dictionary& subDict(const std::string& key) const;
    const std::vector<Token>& tokens(const std::string& key) const;

    // Reject any keyword not in `allowed` (FoamFile is always allowed), naming the valid ones.
    void checkKeys(const std::vector<std::string>& allowed) const;
    // Error helper for callers that validate values themselves: "file:line: keyword 'key': message".
    [[noreturn]] void fail(const std::string& key, const std::string& message) const;

    // Writing: a FoamFile header for generated dictionaries (class dictionary).
    static std::string header(const std::string& location, const std::string& object);

private:
    struct Entry {
        std::string key;
        int line = 0;
        std::vector<Token> value;               // for a plain entry
        std::shared_ptr<Dictionary> dict;       // for a sub-dictionary
    };
    const Entry& entry(const std::string& key) const;
    std::string scope() const;  // what messages call this dictionary: the file, or "sub-dictionary 'a.b'"
    std::string fileName_;
    int line_ = 1;
    std::string name_;  // dotted path of a sub-dictionary, e.g. "geometry.box"; empty for a file
    std::vector<Entry> entries_;
    friend class DictionaryParser;
};

} // namespace sph
