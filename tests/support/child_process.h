#pragma once
// Running a program the way a person's shell would, for tests that drive the
// built `dimple`: its exit status and everything it printed, with a chosen
// working directory and display variables.

#include <string>
#include <vector>

namespace dimple::test {

struct ProcessOptions {
    std::string workingDir;            // empty: the test's own
    std::vector<std::string> unsetEnv; // removed from the child's environment
};

struct ProcessResult {
    int status = -1; // the exit status; 128 + N when killed by signal N
    std::string out;
    std::string err;

    // err split at newlines, a final unterminated line included.
    std::vector<std::string> errLines() const;
};

// argv[0] is looked up in PATH when it has no slash. Stdin is /dev/null.
// Throws std::runtime_error when the program cannot be started at all.
ProcessResult runProcess(const std::vector<std::string>& argv, const ProcessOptions& options = {});

// Whether `name` is an executable somewhere in PATH.
bool onPath(const std::string& name);

} // namespace dimple::test
