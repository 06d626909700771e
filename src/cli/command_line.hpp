// One run of the hymesh command line: argv as main() receives it, the messages (warnings, the
// one-line failure) written to `messages`, the exit status returned (README "Exit codes"). Used
// by main.cpp and by the command-line fuzz target, which runs it many times in one process.
#pragma once
#include <cstdio>

namespace hymesh {

int run_command_line(int argc, char** argv, std::FILE* messages);

}  // namespace hymesh
