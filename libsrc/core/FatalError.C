#include "core/FatalError.H"
#include <iostream>

namespace sph {

std::string where(const std::string& file, int line) {
    if (line > 0) return file + ":" + std::to_string(line) + ": ";
    return file + ": ";
}

int runGuarded(int (*body)(int, char**), int argc, char** argv) {
    try {
        return body(argc, argv);
    } catch (const FatalError& e) {
        std::cerr << "\n" << fatalPrefix() << "\n" << e.what() << "\n" << std::endl;
    } catch (const std::exception& e) {
        std::cerr << "\n" << fatalPrefix() << " (unexpected)\n" << e.what() << "\n" << std::endl;
    }
    return 1;
}

} // namespace sph
