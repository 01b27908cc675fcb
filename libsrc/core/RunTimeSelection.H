// Run-time selection tables in the style of OpenFOAM's runTimeSelectionTables, for choices made on the host
// (shapes, sphError's solutions, function objects): an entry registers itself from its own file,
//     static const SelectionTable<ShapeMaker>::Add addBox("box", makeBox, {"min", "max"});
// and a reader asks the table for the entry a dictionary names. The list of valid choices in a message comes
// from the table, so a new entry needs no edit anywhere else. The choices that change the device loop are
// compile-time tables instead (core/TypeList.H).
#pragma once
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>
#include "dictionary/Dictionary.H"

namespace sph {

template <class Maker>
class SelectionTable {
public:
    struct Entry {
        Maker make;
        std::vector<std::string> keys;   // the keywords the entry reads from its dictionary (checkKeys)
    };

    // The registration an entry's file makes at static initialisation (a function-local table, so the
    // order of the translation units does not matter). A duplicate name is a programming error.
    struct Add {
        Add(const std::string& name, Maker make, std::vector<std::string> keys = {}) {
            if (!table().emplace(name, Entry{make, std::move(keys)}).second) {
                std::fprintf(stderr, "sph: two selection entries named '%s'\n", name.c_str());
                std::abort();
            }
        }
    };

    static const Entry* find(const std::string& name) {
        const auto it = table().find(name);
        return it == table().end() ? nullptr : &it->second;
    }

    // The entry named by `dict`'s keyword `key` (a word among the table's names: an error names the file,
    // the line and the valid choices otherwise).
    static const Entry& select(const Dictionary& dict, const std::string& key) {
        return table().at(dict.word(key, names()));
    }
    static const Entry& select(const Dictionary& dict, const std::string& key, const std::string& fallback) {
        return table().at(dict.word(key, names(), fallback));
    }

    static std::vector<std::string> names() {
        std::vector<std::string> out;
        for (const auto& [name, entry] : table()) out.push_back(name);
        return out;
    }

private:
    static std::map<std::string, Entry>& table() {
        static std::map<std::string, Entry> entries;
        return entries;
    }
};

} // namespace sph
