#include "functionObjects/FunctionObjectList.H"
#include <algorithm>
#include <iomanip>
#include <limits>
#include "dictionary/Dictionary.H"
#include "solver/Engine.H"

namespace sph {

FunctionObjectList::FunctionObjectList(const RunStart& start, bool parallel, const FunctionsSource& source) {
    const Dictionary control =
        Dictionary::readFile(source.dictFile.empty() ? start.caseDir + "/system/controlDict" : source.dictFile);
    if (!control.found("functions")) return;
    const Dictionary& functions = control.subDict("functions");
    struct Enabled {
        std::string name, type;
        const Dictionary* dict;
        FunctionObjectMaker make;
        long executeInterval;
    };
    std::vector<Enabled> enabled;
    for (const std::string& name : functions.keys()) {
        const Dictionary& dict = functions.subDict(name);
        const FunctionObjectTable::Entry& entry = FunctionObjectTable::select(dict, "type");
        std::vector<std::string> keys{"type", "executeInterval", "enabled"};
        keys.insert(keys.end(), entry.keys.begin(), entry.keys.end());
        dict.checkKeys(keys);
        const long interval = dict.integer("executeInterval", 1);
        if (interval < 1) dict.fail("executeInterval", "must be at least 1 (steps), got " + std::to_string(interval));
        if (!dict.boolean("enabled", true)) continue;
        const std::vector<std::string>& only = source.types;
        if (!only.empty() && std::find(only.begin(), only.end(), dict.word("type")) == only.end()) continue;
        if (parallel)
            functions.fail(name, "function objects are not available in a decomposed run (-parallel) yet; run the "
                                 "case serially, or set `enabled no;`");
        enabled.push_back({name, dict.word("type"), &dict, entry.make, interval});
    }
    for (const Enabled& e : enabled) objects_.push_back({e.make(e.name, *e.dict, start), e.type, e.executeInterval});
}

bool FunctionObjectList::dueAfterGuards(std::int64_t step) const {
    return std::any_of(objects_.begin(), objects_.end(), [&](const Scheduled& s) { return due(s, step) && !s.object->stepBehind(); });
}

void FunctionObjectList::run(Scheduled& s, Engine& engine, std::int64_t step, double time) {
    Stopwatch::add(s.seconds, [&] { s.object->execute(engine, step, time); });
    s.lastStep = step;
    ++s.executions;
}

void FunctionObjectList::execute(Engine& engine, std::int64_t step, double time) {
    for (Scheduled& s : objects_)
        if (due(s, step)) run(s, engine, step, time);
}

void FunctionObjectList::end(Engine& engine, std::int64_t step, double time) {
    for (Scheduled& s : objects_)
        if (s.lastStep != step) run(s, engine, step, time);
    settle(engine, std::numeric_limits<std::int64_t>::max());
}

void FunctionObjectList::settle(Engine& engine, std::int64_t failedStep) {
    if (std::none_of(objects_.begin(), objects_.end(), [](const Scheduled& s) { return s.object->stepBehind(); })) return;
    engine.synchronize();
    for (Scheduled& s : objects_) Stopwatch::add(s.seconds, [&] { s.object->settle(engine, failedStep); });
}

void FunctionObjectList::summarise(std::ostream& log) const {
    if (objects_.empty()) return;
    log << "Function objects:";
    for (const Scheduled& s : objects_)
        log << " " << s.object->name() << " " << std::fixed << std::setprecision(2) << s.seconds << " s in " << s.executions
            << " executions (" << std::setprecision(3) << 1e3 * s.seconds / double(std::max(1L, s.executions)) << " ms each)"
            << std::defaultfloat << std::setprecision(6);
    log << "\n";
}

void FunctionObjectList::describe(std::ostream& log) const {
    if (objects_.empty()) return;
    log << "Functions  :";
    for (const Scheduled& s : objects_)
        log << " " << s.object->name() << " (" << s.type << ", every " << s.executeInterval << " step"
            << (s.executeInterval == 1 ? "" : "s") << ")";
    log << "\n";
}

} // namespace sph
