#include "DictionaryMutator.H"
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iterator>
#include <string_view>

namespace sphtest {

namespace {

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool isPunctuation(char c) { return std::string_view("{}();").find(c) != std::string_view::npos; }

std::string quoted(const std::string& s) { return "'" + escaped(s) + "'"; }

const char* kindName(Mutation::Kind kind) {
    static const char* const names[] = {"deleteSpan",  "strayPunctuation", "replaceNumber", "truncate",
                                        "insertBytes", "duplicateLine",    "swapTokens",    "secondWord"};
    return names[kind];
}

} // namespace

std::string escaped(const std::string& s) {
    std::string out;
    for (unsigned char c : s) {
        if (c == '\n') {
            out += "\\n";
        } else if (c < 0x20 || c >= 0x7F) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned>(c));
            out += hex;
        } else {
            out += static_cast<char>(c);
        }
    }
    return out;
}

DictionaryMutator::DictionaryMutator(std::string text, std::uint32_t seed) : text_(std::move(text)), rng_(seed) {
    const std::string& s = text_;
    std::size_t i = 0;
    while (i < s.size()) {
        if (isSpace(s[i])) {
            ++i;
        } else if (s.compare(i, 2, "//") == 0) {
            i = std::min(s.find('\n', i), s.size());
        } else if (s.compare(i, 2, "/*") == 0) {
            i = std::min(s.find("*/", i + 2), s.size() - 2) + 2;
        } else if (s[i] == '"') {
            const std::size_t end = std::min(s.find('"', i + 1), s.size() - 1);
            spans_.push_back({i, end + 1 - i, 's'});
            i = end + 1;
        } else if (isPunctuation(s[i])) {
            spans_.push_back({i++, 1, 'p'});
        } else {
            const std::size_t begin = i;
            while (i < s.size() && !isSpace(s[i]) && !isPunctuation(s[i]) && s[i] != '"' && s.compare(i, 2, "//") != 0 &&
                   s.compare(i, 2, "/*") != 0)
                ++i;
            const char first = s[begin], second = i > begin + 1 ? s[begin + 1] : ' ';
            const bool number = isDigit(first) || ((first == '-' || first == '+' || first == '.') && isDigit(second));
            spans_.push_back({begin, i - begin, number ? 'n' : 'w'});
        }
    }
}

int DictionaryMutator::lineAt(std::size_t offset) const {
    return 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + std::min(offset, text_.size()), '\n'));
}

std::vector<std::size_t> DictionaryMutator::spansOfKind(char kind) const {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < spans_.size(); ++i)
        if (spans_[i].kind == kind) out.push_back(i);
    return out;
}

std::vector<std::size_t> DictionaryMutator::singleValueEntries() const {
    auto punctuation = [&](std::size_t i, const char* which) {
        return i < spans_.size() && spans_[i].kind == 'p' && std::string_view(which).find(text_[spans_[i].begin]) !=
                                                                  std::string_view::npos;
    };
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i + 2 < spans_.size(); ++i) {
        if (spans_[i].kind != 'w' || (i > 0 && !punctuation(i - 1, ";{}"))) continue;
        std::size_t last = i + 1;  // the value's last token: the value itself, or the ')' closing a list
        if (punctuation(last, "(")) {
            for (int depth = 0; last < spans_.size(); ++last) {
                depth += punctuation(last, "(") ? 1 : punctuation(last, ")") ? -1 : 0;
                if (depth == 0) break;
            }
        } else if (spans_[last].kind == 'p') {
            continue;
        }
        if (punctuation(last + 1, ";")) out.push_back(i);
    }
    return out;
}

Mutation DictionaryMutator::next() {
    Mutation m;
    std::string& t = m.text;
    const std::string& s = text_;
    for (;;) {  // until a kind that applies to this text is drawn
        m.kind = static_cast<Mutation::Kind>(pick(Mutation::kindCount));
        t = s;
        std::string what;
        std::size_t where = 0;
        switch (m.kind) {
        case Mutation::deleteSpan: {
            if (s.empty()) continue;
            where = pick(s.size());
            const std::size_t size = 1 + pick(std::min<std::size_t>(40, s.size() - where));
            what = "removed " + quoted(s.substr(where, size));
            t.erase(where, size);
            break;
        }
        case Mutation::strayPunctuation: {
            where = pick(s.size() + 1);
            const std::string c(1, "{};()"[pick(5)]);
            what = "inserted " + quoted(c);
            t.insert(where, c);
            break;
        }
        case Mutation::replaceNumber: {
            const std::vector<std::size_t> numbers = spansOfKind('n');
            if (numbers.empty()) continue;
            const Span& n = spans_[numbers[pick(numbers.size())]];
            const std::string old = tokenText(n);
            const std::string negated = old[0] == '-' ? old.substr(1) : "-" + old;
            const std::string choices[] = {"1e308", "1e400", "-1e400", "1e-400", negated, "nan", "inf", "-inf", "-0"};
            const std::string replacement = choices[pick(std::size(choices))];
            where = n.begin;
            what = "replaced " + quoted(old) + " by " + quoted(replacement);
            t.replace(n.begin, n.size, replacement);
            break;
        }
        case Mutation::truncate:
            where = pick(s.size() + 1);
            what = "cut off after " + std::to_string(where) + " of " + std::to_string(s.size()) + " bytes";
            t.resize(where);
            break;
        case Mutation::insertBytes: {
            where = pick(s.size() + 1);
            std::string bytes;
            for (std::size_t k = 0, count = 1 + pick(3); k < count; ++k)
                bytes += pick(4) == 0 ? '\0' : static_cast<char>(0x80 + pick(0x80));
            what = "inserted " + quoted(bytes);
            t.insert(where, bytes);
            break;
        }
        case Mutation::duplicateLine: {
            where = s.rfind('\n', pick(s.size() + 1));
            where = where == std::string::npos ? 0 : where + 1;
            const std::size_t end = std::min(s.find('\n', where), s.size());
            const std::string line = s.substr(where, end - where) + "\n";
            what = "repeated " + quoted(line);
            t.insert(where, line);
            break;
        }
        case Mutation::swapTokens: {
            if (spans_.size() < 2) continue;
            std::size_t a = pick(spans_.size()), b = pick(spans_.size());
            if (tokenText(spans_[a]) == tokenText(spans_[b])) continue;
            if (a > b) std::swap(a, b);
            const Span &first = spans_[a], &second = spans_[b];
            where = first.begin;
            what = "swapped " + quoted(tokenText(first)) + " and " + quoted(tokenText(second)) + " (line " +
                   std::to_string(lineAt(second.begin)) + ")";
            t = s.substr(0, first.begin) + tokenText(second) +
                s.substr(first.begin + first.size, second.begin - first.begin - first.size) + tokenText(first) +
                s.substr(second.begin + second.size);
            break;
        }
        case Mutation::secondWord: {
            const std::vector<std::size_t> entries = singleValueEntries(), words = spansOfKind('w');
            if (entries.empty()) continue;
            const std::size_t key = entries[pick(entries.size())];
            const std::string word = tokenText(spans_[words[pick(words.size())]]);
            const bool beforeValue = pick(2) == 0;
            // The ';' ends the entry: the value runs up to it, so the word goes at its start or its end.
            const std::size_t semicolon = s.find(';', spans_[key + 1].begin);
            where = beforeValue ? spans_[key + 1].begin : semicolon;
            t.insert(where, beforeValue ? word + " " : " " + word);
            m.keyword = tokenText(spans_[key]);
            const std::size_t lineStart = spans_[key].begin;
            what = "made " + quoted(t.substr(lineStart, t.find(';', lineStart) + 1 - lineStart));
            break;
        }
        }
        m.description = std::string(kindName(m.kind)) + " at line " + std::to_string(lineAt(where)) + ": " + what;
        return m;
    }
}

} // namespace sphtest
