// The coefficients of one scheme entry (artificialCoeffs { tau 0.02; }), as the user gave them. The entry that
// reads them owns their names, bounds and defaults (it reads with readNumber and looks up with number(key,
// default)), so a new entry adds no field to PhysicsParameters.
#pragma once
#include <map>
#include <string>
#include "dictionary/Dictionary.H"

namespace sph {

struct Coefficients {
    std::map<std::string, double> numbers;
    std::map<std::string, std::string> words;
    double number(const std::string& key, double fallback) const {
        const auto it = numbers.find(key);
        return it == numbers.end() ? fallback : it->second;
    }
    std::string word(const std::string& key, const std::string& fallback) const {
        const auto it = words.find(key);
        return it == words.end() ? fallback : it->second;
    }
};

enum class Bound { any, nonNegative, positive };

// Keeps `key` of `coeffs` when given (an error naming the file, line and keyword when it breaks the bound).
inline void readNumber(const Dictionary& coeffs, const std::string& key, Bound bound, Coefficients& c) {
    if (!coeffs.found(key)) return;
    const double value = bound == Bound::positive ? coeffs.positiveScalar(key) : coeffs.scalar(key);
    if (bound == Bound::nonNegative && value < 0) coeffs.fail(key, "must not be negative");
    c.numbers[key] = value;
}

} // namespace sph
