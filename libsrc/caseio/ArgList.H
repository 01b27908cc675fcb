// Command-line arguments as OpenFOAM spells them: single-dash options (-case DIR, -time T,
// -latestTime, -help), checked against the application's list; an unknown option is an error.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace sph {

struct OptionSpec {
    std::string name;      // without the dash
    std::string argument;  // empty: a switch; else the name of its value, shown in -help
    std::string help;
};

class ArgList {
public:
    // Parses argv; -case and -help are always there. On -help prints usage and exits 0.
    ArgList(int argc, char** argv, const std::string& description, const std::vector<OptionSpec>& options);

    const std::string& caseDir() const { return caseDir_; }
    bool found(const std::string& name) const { return values_.count(name) > 0; }
    const std::string& value(const std::string& name) const;
    double scalar(const std::string& name) const;
    const std::string& commandLine() const { return commandLine_; }
    const std::string& executable() const { return executable_; }

    // The standard time-selection options of post-processing utilities.
    static std::vector<OptionSpec> timeOptions();

private:
    std::string executable_, commandLine_, caseDir_ = ".";
    std::map<std::string, std::string> values_;
};

} // namespace sph
