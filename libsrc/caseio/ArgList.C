#include "caseio/ArgList.H"
#include <cstdlib>
#include <iostream>
#include <boost/program_options.hpp>
#include "core/FatalError.H"

namespace sph {

namespace {

void printUsage(const std::string& exe, const std::string& description, const std::vector<OptionSpec>& options) {
    std::cout << "\nUsage: " << exe << " [OPTIONS]\n\n" << description << "\n\nOptions:\n";
    for (const OptionSpec& o : options) {
        std::string left = "  -" + o.name + (o.argument.empty() ? "" : " <" + o.argument + ">");
        if (left.size() < 24) left.resize(24, ' ');
        std::cout << left << " " << o.help << "\n";
    }
    std::cout << std::endl;
}

} // namespace

std::vector<OptionSpec> ArgList::timeOptions() {
    return {{"time", "ranges", "Select time directories: a time or a comma-separated list (e.g. 0.5,1)"},
            {"latestTime", "", "Select the latest time directory only"}};
}

ArgList::ArgList(int argc, char** argv, const std::string& description, const std::vector<OptionSpec>& extra) {
    std::vector<OptionSpec> options = {{"case", "dir", "Case directory (default: the current directory)"}};
    options.insert(options.end(), extra.begin(), extra.end());
    options.push_back({"help", "", "Print this usage and exit"});
    executable_ = argc > 0 ? argv[0] : "sph";
    const std::size_t slash = executable_.rfind('/');
    if (slash != std::string::npos) executable_ = executable_.substr(slash + 1);
    commandLine_ = executable_;
    for (int i = 1; i < argc; ++i) commandLine_ += std::string(" ") + argv[i];

    // boost::program_options with long options "disguised" behind one dash, as OpenFOAM writes them.
    namespace po = boost::program_options;
    po::options_description described;
    std::string valid;
    for (const OptionSpec& o : options) {
        valid += (valid.empty() ? "-" : ", -") + o.name;
        if (o.argument.empty()) described.add_options()(o.name.c_str(), o.help.c_str());
        else described.add_options()(o.name.c_str(), po::value<std::string>(), o.help.c_str());
    }
    po::variables_map vm;
    try {
        const int style = (po::command_line_style::unix_style ^ po::command_line_style::allow_guessing) |
                          po::command_line_style::allow_long_disguise;
        po::store(po::command_line_parser(argc, argv).options(described).style(style).run(), vm);
    } catch (const po::error& e) {
        throw FatalError(std::string(e.what()) + "; valid options: " + valid);
    }
    if (vm.count("help")) {
        printUsage(executable_, description, options);
        std::exit(0);
    }
    for (const OptionSpec& o : options)
        if (vm.count(o.name)) values_[o.name] = o.argument.empty() ? "" : vm[o.name].as<std::string>();
    if (found("case")) caseDir_ = value("case");
    if (found("time") && found("latestTime")) throw FatalError("give -time or -latestTime, not both");
}

const std::string& ArgList::value(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end()) throw FatalError("option -" + name + " was not given");
    return it->second;
}

double ArgList::scalar(const std::string& name) const {
    const std::string& v = value(name);
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0') throw FatalError("option -" + name + ": expected a number, got '" + v + "'");
    return x;
}

} // namespace sph
