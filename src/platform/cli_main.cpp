// fivebar-headless: the command line. The commands that need no GL (simulate, fk, ik,
// lessons) run here, in a binary that links neither ImGui nor libOSMesa, so a script that
// calls `simulate` a thousand times does not pay libOSMesa's start-up (it maps libLLVM: about
// 50 ms of CPU before main). Every other command (render, fuzz, help, and the usage text)
// belongs to fivebar-headless-gl, installed beside this binary: it is exec'd with the same
// arguments, so both spell one interface.
#include "io/kinematics_command.hpp"
#include "io/lessons.hpp"
#include "io/rrr_lessons.hpp"
#include "io/simulate_command.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace {

constexpr const char* kGlBinary = "fivebar-headless-gl";

// The directory of this executable (from /proc/self/exe), with a trailing '/'; "" if unknown.
std::string selfDirectory() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  const std::string path(buf, static_cast<size_t>(n));
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

int execGlBinary(char** argv) {
  const std::string gl = selfDirectory() + kGlBinary;
  argv[0] = const_cast<char*>(gl.c_str());
  execv(gl.c_str(), argv);
  std::fprintf(stderr,
               "fivebar-headless: this command needs %s beside this binary, and it cannot be run: %s (%s).\n"
               "Build it with: cmake --build build/native --target fivebar-headless\n",
               kGlBinary, gl.c_str(), std::strerror(errno));
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2) {
    const std::string cmd = argv[1];
    const std::vector<std::string> args(argv + 2, argv + argc);
    if (cmd == "simulate") return fivebar::runSimulateCommand(args, std::cout, std::cerr);
    if (cmd == "fk" || cmd == "ik") return fivebar::runKinematicsCommand(cmd, args, std::cout, std::cerr);
    if (cmd == "lessons" && args.empty()) {
      for (const fivebar::Lesson* l : fivebar::allLessons()) std::printf("%s\t%s\n", l->id.c_str(), l->title.c_str());
      return 0;
    }
  }
  return execGlBinary(argv);
}
