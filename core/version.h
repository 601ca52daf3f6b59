#pragma once
// Identity of this build: one line, the same for the GUI, the CLI and the simulator.
#include <string>

namespace northseek {

const char* versionString();      // "0.1.0"
const char* gitRevision();        // short hash, or "unknown" outside a checkout
std::string versionLine(const std::string& program);  // "northseek-cli 0.1.0 (git 1a2b3c4d5e)"

} // namespace northseek
