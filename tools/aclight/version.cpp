// `aclight version`: the library version.
#include <iostream>

#include "command.hpp"

inline namespace ACLIGHT_FILE_LOCAL {
aclight::cli::CommandRegistrar reg{"version", "print the aclight version", [](CLI::App&) {
                                     return aclight::cli::Runner{[] {
                                       std::cout << "aclight " << ACLIGHT_VERSION_STRING << "\n";
                                       return 0;
                                     }};
                                   }};
}  // namespace ACLIGHT_FILE_LOCAL
