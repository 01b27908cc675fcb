// OpenFOAM-syntax dictionary: a tokenizer that strips comments and records line numbers, then a
// recursive-descent parser (entries, sub-dictionaries, nested lists). Values stay as tokens until a typed
// getter asks for them, so every conversion error can name the file, the entry's line and the keyword.
#include "dictionary/Dictionary.H"

#include "core/FatalError.H"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string_view>

namespace sph {

namespace {

// One lexical unit. Punctuation is kept apart from value tokens so the parser can tell structure from data.
struct Lexeme {
    enum Kind { Word, Number, String, LBrace, RBrace, LParen, RParen, Semicolon, End } kind;
    std::string text;  // as written; String without its quotes
    int line;
};

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Decimal numbers only: [+-] digits [. digits] [e [+-] digits]. Checked by hand because strtod would also
// take "inf", "nan" and hex, which in a dictionary are words.
bool isNumber(const std::string& s) {
    size_t i = 0;
    auto digits = [&] {
        size_t n = 0;
        for (; i < s.size() && isDigit(s[i]); ++i) ++n;
        return n;
    };
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    size_t mantissa = digits();
    if (i < s.size() && s[i] == '.') {
        ++i;
        mantissa += digits();
    }
    if (mantissa == 0) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        if (digits() == 0) return false;
    }
    return i == s.size();
}

// Whether a decimal number is one a double holds: 1e400 would read as inf, and 1e-400 as 0 although its
// digits say it is not.
bool inDoubleRange(const std::string& number) {
    const double v = std::strtod(number.c_str(), nullptr);
    if (std::isinf(v)) return false;
    return v != 0 || number.substr(0, number.find_first_of("eE")).find_first_of("123456789") == std::string::npos;
}

// The length of the UTF-8 sequence that starts at s[i], or 0 where none does (RFC 3629: no overlong
// forms, no surrogates, nothing above U+10FFFF).
size_t utf8Length(const std::string& s, size_t i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) return 1;
    const size_t size = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 0;
    if (size == 0 || i + size > s.size()) return 0;
    unsigned long code = c & (0x7F >> size);
    for (size_t k = 1; k < size; ++k) {
        const unsigned char next = static_cast<unsigned char>(s[i + k]);
        if ((next & 0xC0) != 0x80) return 0;
        code = code << 6 | (next & 0x3F);
    }
    static const unsigned long smallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < smallest[size] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
    return size;
}

std::string hexByte(char c) {
    static const char digits[] = "0123456789ABCDEF";
    const unsigned char b = static_cast<unsigned char>(c);
    return std::string("0x") + digits[b >> 4] + digits[b & 15];
}

// A dictionary is UTF-8 text: a byte that is not (a file in another encoding, or not text at all) or a
// control character other than white space is an error at its line, comments included, so no message
// ever quotes bytes a terminal cannot show and no NUL cuts a message short.
void checkText(const std::string& s, const std::string& file) {
    int line = 1;
    for (size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c == 0)
            throw FatalError(where(file, line) + "NUL byte (0x00) in the text: is this a binary file?");
        if ((c < 0x20 && !isSpace(s[i])) || c == 0x7F)
            throw FatalError(where(file, line) + "control character " + hexByte(s[i]) + " in the text");
        const size_t size = utf8Length(s, i);
        if (size == 0)
            throw FatalError(where(file, line) + "byte " + hexByte(s[i]) +
                             " is not UTF-8 text: save the file as UTF-8 (or ASCII)");
        if (c == '\n') ++line;
        i += size;
    }
}

std::vector<Lexeme> tokenize(const std::string& s, const std::string& file) {
    checkText(s, file);
    constexpr std::string_view punctuation = "{}();";
    std::vector<Lexeme> out;
    int line = 1;
    // A UTF-8 byte order mark, as some editors write at the start of a file, is not part of the text.
    size_t i = s.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
    while (i < s.size()) {
        const char c = s[i];
        if (c == '\n') {
            ++line;
            ++i;
        } else if (isSpace(c)) {
            ++i;
        } else if (s.compare(i, 2, "//") == 0) {
            i = std::min(s.find('\n', i), s.size());
        } else if (s.compare(i, 2, "/*") == 0) {
            const size_t end = s.find("*/", i + 2);
            if (end == std::string::npos)
                throw FatalError(where(file, line) + "comment '/*' is not closed (missing '*/')");
            line += static_cast<int>(std::count(s.begin() + i, s.begin() + end, '\n'));
            i = end + 2;
        } else if (c == '"') {
            // Strings end on their own line: an unclosed quote is then reported where it is, instead of
            // swallowing the rest of the file.
            const size_t end = s.find_first_of("\"\n", i + 1);
            if (end == std::string::npos || s[end] != '"')
                throw FatalError(where(file, line) + "string is not closed (missing '\"' on this line)");
            out.push_back({Lexeme::String, s.substr(i + 1, end - i - 1), line});
            i = end + 1;
        } else if (punctuation.find(c) != std::string_view::npos) {
            static const Lexeme::Kind kinds[] = {Lexeme::LBrace, Lexeme::RBrace, Lexeme::LParen,
                                                 Lexeme::RParen, Lexeme::Semicolon};
            out.push_back({kinds[punctuation.find(c)], std::string(1, c), line});
            ++i;
        } else {
            // A word or number runs up to white space, punctuation, a quote or a comment ("a/b" is one word).
            const size_t start = i;
            while (i < s.size() && !isSpace(s[i]) && s[i] != '"' &&
                   punctuation.find(s[i]) == std::string_view::npos && s.compare(i, 2, "//") != 0 &&
                   s.compare(i, 2, "/*") != 0)
                ++i;
            std::string text = s.substr(start, i - start);
            out.push_back({isNumber(text) ? Lexeme::Number : Lexeme::Word, std::move(text), line});
        }
    }
    out.push_back({Lexeme::End, "end of file", line});
    return out;
}

std::string inQuotes(const std::string& s) { return "'" + s + "'"; }

// A value as it would be written back, for "got '...'" in messages.
std::string render(const std::vector<Token>& tokens);
std::string render(const Token& t) {
    switch (t.kind) {
    case Token::String: return "\"" + t.text + "\"";
    case Token::List: return "(" + render(t.items) + ")";
    default: return t.text;
    }
}
std::string render(const std::vector<Token>& tokens) {
    std::string out;
    for (const Token& t : tokens) out += (out.empty() ? "" : " ") + render(t);
    return out;
}

// "a", "a or b", "a, b or c".
std::string orList(const std::vector<std::string>& words) {
    std::string out;
    for (size_t i = 0; i < words.size(); ++i)
        out += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
    return out;
}

// The value of `key` when it is exactly one token of one of `kinds`; otherwise "expected <what>, got ...".
const Token& single(const Dictionary& d, const std::string& key, const std::string& what,
                    std::initializer_list<Token::Kind> kinds) {
    const std::vector<Token>& v = d.tokens(key);
    if (v.size() != 1 || std::find(kinds.begin(), kinds.end(), v[0].kind) == kinds.end())
        d.fail(key, "expected " + what + ", got " + inQuotes(render(v)));
    return v[0];
}

// The parser has checked that the number is in range.
double toDouble(const Token& t) { return std::strtod(t.text.c_str(), nullptr); }

// The numbers of a list value `( 1 2 3 )`; `what` describes the expected value for the message.
std::vector<double> numbers(const Dictionary& d, const std::string& key, const std::string& what) {
    const Token& list = single(d, key, what, {Token::List});
    std::vector<double> out;
    for (const Token& t : list.items) {
        if (t.kind != Token::Number) d.fail(key, "expected " + what + ", got " + inQuotes(render(list)));
        out.push_back(toDouble(t));
    }
    return out;
}

} // namespace

// Builds dictionaries from the lexemes of one text; it is a friend so it can fill the private entries.
class DictionaryParser {
public:
    DictionaryParser(const std::string& text, const std::string& file)
        : file_(file), lexemes_(tokenize(text, file)) {}

    Dictionary parseFile() {
        Dictionary d;
        d.fileName_ = file_;
        parseEntries(d, nullptr);
        return d;
    }

private:
    [[noreturn]] void error(int line, const std::string& message) const {
        throw FatalError(where(file_, line) + message);
    }
    // next() stays on the final End lexeme, so every loop sees the end of the text and can report it.
    // The vector is never modified after tokenize, so references into it stay valid.
    const Lexeme& next() { return lexemes_[pos_ < lexemes_.size() - 1 ? pos_++ : pos_]; }
    const Lexeme& peek() const { return lexemes_[pos_]; }

    // Entries up to the '}' matching `open` or, for a file (open == nullptr), up to the end of the text.
    void parseEntries(Dictionary& d, const Lexeme* open) {
        for (;;) {
            const Lexeme& t = next();
            if (t.kind == Lexeme::End) {
                if (open) error(open->line, "sub-dictionary '" + d.name_ + "' is not closed (missing '}')");
                return;
            }
            if (t.kind == Lexeme::RBrace) {
                if (!open) error(t.line, "'}' without matching '{'");
                return;
            }
            if (t.kind != Lexeme::Word)
                error(t.line, "expected a keyword, got " +
                                  inQuotes(t.kind == Lexeme::String ? "\"" + t.text + "\"" : t.text));
            parseEntry(d, t);
        }
    }

    void parseEntry(Dictionary& d, const Lexeme& key) {
        for (const Dictionary::Entry& e : d.entries_)
            if (e.key == key.text)
                error(key.line, "duplicate keyword " + inQuotes(key.text) + " (first given on line " +
                                    std::to_string(e.line) + ")");
        Dictionary::Entry e;
        e.key = key.text;
        e.line = key.line;
        if (peek().kind == Lexeme::LBrace) {
            const Lexeme& open = next();
            e.dict = std::make_shared<Dictionary>();
            e.dict->fileName_ = file_;
            e.dict->line_ = open.line;
            e.dict->name_ = d.name_.empty() ? key.text : d.name_ + "." + key.text;
            parseEntries(*e.dict, &open);
            if (peek().kind == Lexeme::Semicolon) next();  // "key { ... };" is common and harmless
        } else {
            e.value = parseValue(key);
        }
        d.entries_.push_back(std::move(e));
    }

    // Tokens up to the ';' of the entry `key`.
    std::vector<Token> parseValue(const Lexeme& key) {
        std::vector<Token> value;
        const std::string name = "keyword " + inQuotes(key.text);
        for (;;) {
            const Lexeme& t = next();
            switch (t.kind) {
            case Lexeme::Semicolon:
                if (value.empty()) error(key.line, name + " has no value");
                return value;
            case Lexeme::End: error(key.line, name + ": missing ';' at end of file");
            case Lexeme::LParen: value.push_back(parseList(name, t)); break;
            case Lexeme::RParen: error(t.line, name + ": ')' without matching '('");
            // A brace inside a value almost always means the ';' of this entry was forgotten.
            case Lexeme::LBrace:
            case Lexeme::RBrace: error(key.line, name + ": missing ';' before " + inQuotes(t.text));
            default: value.push_back(valueToken(name, t));
            }
        }
    }

    // The items up to the ')' matching `open`; lists may nest.
    Token parseList(const std::string& name, const Lexeme& open) {
        Token list;
        list.kind = Token::List;
        list.line = open.line;
        for (;;) {
            const Lexeme& t = next();
            switch (t.kind) {
            case Lexeme::RParen: return list;
            case Lexeme::LParen: list.items.push_back(parseList(name, t)); break;
            case Lexeme::End: error(open.line, name + ": list '(' is not closed (missing ')')");
            case Lexeme::Semicolon:
            case Lexeme::LBrace:
            case Lexeme::RBrace: error(t.line, name + ": missing ')' before " + inQuotes(t.text));
            default: list.items.push_back(valueToken(name, t));
            }
        }
    }

    // A number no double holds is an error where it is written, whichever reader would have read it.
    Token valueToken(const std::string& name, const Lexeme& t) const {
        if (t.kind == Lexeme::Number && !inDoubleRange(t.text))
            error(t.line, name + ": number " + inQuotes(t.text) +
                              " is out of range: a double holds 0 and magnitudes from 4.9e-324 to 1.8e308");
        Token out;
        out.kind = t.kind == Lexeme::Number   ? Token::Number
                   : t.kind == Lexeme::String ? Token::String
                                              : Token::Word;
        out.text = t.text;
        out.line = t.line;
        return out;
    }

    std::string file_;
    std::vector<Lexeme> lexemes_;
    size_t pos_ = 0;
};

Dictionary Dictionary::readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    // An ifstream opens a directory without complaint; reading it then fails obscurely, so reject it here.
    if (!in || std::filesystem::is_directory(path))
        throw FatalError(where(path, 0) + "cannot open dictionary file (missing or unreadable)");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw FatalError(where(path, 0) + "error while reading dictionary file");
    return parse(text, path);
}

Dictionary Dictionary::parse(const std::string& text, const std::string& fileName) {
    Dictionary d = DictionaryParser(text, fileName).parseFile();
    // No reader asks for the header's entries, so they are checked here: OpenFOAM's keywords, one value
    // each, and format ascii, the only one this parser reads.
    if (d.found("FoamFile")) {
        const Dictionary& header = d.subDict("FoamFile");
        header.checkKeys({"version", "format", "arch", "note", "class", "location", "object"});
        for (const std::string& key : header.keys())
            single(header, key, "one word, number or string", {Token::Word, Token::Number, Token::String});
        header.word("format", {"ascii"}, "ascii");
    }
    return d;
}

std::string Dictionary::scope() const {
    return name_.empty() ? fileName_ : "sub-dictionary " + inQuotes(name_);
}

const Dictionary::Entry& Dictionary::entry(const std::string& key) const {
    for (const Entry& e : entries_)
        if (e.key == key) return e;
    // A file-level key has no line to point at; a sub-dictionary's has the line where it opens.
    if (name_.empty()) throw FatalError(where(fileName_, 0) + "keyword " + inQuotes(key) + " is missing");
    throw FatalError(where(fileName_, line_) + "keyword " + inQuotes(key) + " is missing in " + scope());
}

bool Dictionary::found(const std::string& key) const {
    return std::any_of(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
}

bool Dictionary::isDict(const std::string& key) const { return found(key) && entry(key).dict; }

std::vector<std::string> Dictionary::keys() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_)
        if (e.key != "FoamFile") out.push_back(e.key);
    return out;
}

int Dictionary::lineOf(const std::string& key) const { return entry(key).line; }

double Dictionary::scalar(const std::string& key) const {
    return toDouble(single(*this, key, "a number", {Token::Number}));
}

double Dictionary::scalar(const std::string& key, double fallback) const {
    return found(key) ? scalar(key) : fallback;
}

double Dictionary::positiveScalar(const std::string& key) const {
    const double v = scalar(key);
    if (!(v > 0)) fail(key, "expected a positive number, got " + inQuotes(tokens(key)[0].text));
    return v;
}

long Dictionary::integer(const std::string& key) const {
    const Token& t = single(*this, key, "an integer", {Token::Number});
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(t.text.c_str(), &end, 10);
    if (*end != '\0' || errno == ERANGE) fail(key, "expected an integer, got " + inQuotes(t.text));
    return v;
}

long Dictionary::integer(const std::string& key, long fallback) const {
    return found(key) ? integer(key) : fallback;
}

std::string Dictionary::word(const std::string& key) const {
    return single(*this, key, "a word", {Token::Word, Token::String}).text;
}

std::string Dictionary::word(const std::string& key, const std::vector<std::string>& valid) const {
    std::string w = word(key);
    if (std::find(valid.begin(), valid.end(), w) == valid.end())
        fail(key, "bad value " + inQuotes(w) + "; expected " + orList(valid));
    return w;
}

std::string Dictionary::word(const std::string& key, const std::vector<std::string>& valid,
                             const std::string& fallback) const {
    return found(key) ? word(key, valid) : fallback;
}

bool Dictionary::boolean(const std::string& key, bool fallback) const {
    if (!found(key)) return fallback;
    const std::string what = "yes/no, true/false or on/off";
    const std::string w = single(*this, key, what, {Token::Word}).text;
    if (w == "yes" || w == "true" || w == "on") return true;
    if (w == "no" || w == "false" || w == "off") return false;
    fail(key, "expected " + what + ", got " + inQuotes(w));
}

std::vector<double> Dictionary::scalarList(const std::string& key) const {
    return numbers(*this, key, "a list of numbers ( ... )");
}

std::vector<double> Dictionary::vector(const std::string& key, int size) const {
    const std::string what = "a list of " + std::to_string(size) + " numbers";
    std::vector<double> v = numbers(*this, key, what);
    if (static_cast<int>(v.size()) != size)
        fail(key, "expected " + what + ", got " + inQuotes(render(tokens(key))));
    return v;
}

std::vector<std::vector<double>> Dictionary::vectorList(const std::string& key, int size) const {
    const std::string item = "(" + std::to_string(size) + (size == 1 ? " number)" : " numbers)");
    const Token& list = single(*this, key, "a list of " + item + " ( ... )", {Token::List});
    std::vector<std::vector<double>> out;
    for (const Token& t : list.items) {
        bool good = t.kind == Token::List && static_cast<int>(t.items.size()) == size;
        for (const Token& number : t.items) good = good && number.kind == Token::Number;
        if (!good)
            throw FatalError(where(fileName_, t.line > 0 ? t.line : lineOf(key)) + "keyword " + inQuotes(key) + ": entry " +
                             std::to_string(out.size() + 1) + " " + inQuotes(render(t)) + " is not " + item);
        std::vector<double> v;
        for (const Token& number : t.items) v.push_back(toDouble(number));
        out.push_back(v);
    }
    return out;
}

std::vector<std::string> Dictionary::wordList(const std::string& key) const {
    const std::string what = "a list of words ( ... )";
    const Token& list = single(*this, key, what, {Token::List});
    std::vector<std::string> out;
    for (const Token& t : list.items) {
        if (t.kind != Token::Word && t.kind != Token::String)
            fail(key, "expected " + what + ", got " + inQuotes(render(list)));
        out.push_back(t.text);
    }
    return out;
}

const Dictionary& Dictionary::subDict(const std::string& key) const {
    const Entry& e = entry(key);
    if (!e.dict) fail(key, "expected a sub-dictionary { ... }, got " + inQuotes(render(e.value)));
    return *e.dict;
}

const std::vector<Token>& Dictionary::tokens(const std::string& key) const {
    const Entry& e = entry(key);
    if (e.dict) fail(key, "expected a value, got a sub-dictionary");
    return e.value;
}

void Dictionary::checkKeys(const std::vector<std::string>& allowed) const {
    for (const Entry& e : entries_) {
        if (e.key == "FoamFile" || std::find(allowed.begin(), allowed.end(), e.key) != allowed.end())
            continue;
        std::string list;
        for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
        throw FatalError(where(fileName_, e.line) + "unknown keyword " + inQuotes(e.key) + " in " + scope() +
                         "; valid keywords: " + (list.empty() ? "none" : list));
    }
}

void Dictionary::fail(const std::string& key, const std::string& message) const {
    const int line = found(key) ? lineOf(key) : name_.empty() ? 0 : line_;
    throw FatalError(where(fileName_, line) + "keyword " + inQuotes(key) + ": " + message);
}

std::string Dictionary::header(const std::string& location, const std::string& object) {
    return "/*--------------------------------*- C++ -*----------------------------------*\\\n"
           "  sph: weakly-compressible SPH solver, OpenFOAM-style case files\n"
           "\\*---------------------------------------------------------------------------*/\n"
           "FoamFile\n"
           "{\n"
           "    format      ascii;\n"
           "    class       dictionary;\n"
           "    location    \"" + location + "\";\n"
           "    object      " + object + ";\n"
           "}\n"
           "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
}

} // namespace sph
