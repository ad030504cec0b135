// The regression runner: a main() for a fuzz target (linked with one *_reader_fuzzer.cpp) that
// feeds it every file of the given directories (recursively, in name order) and files, once
// each, as libFuzzer does when given files. Built with any compiler and no sanitizer, for the
// CTest tests fuzz.regressions.*; under scripts/sanitize.sh it runs with ASan/UBSan too.
//
//   run_corpus <directory or file>...
//
// Exit status: 0 when every input ran (the target returns; InputError is caught inside it);
// 2 when a path is missing or there is no input at all. A crash or an escaping exception ends
// the process abnormally, after the input's name has been printed.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs_under(const fs::path& path) {
  std::vector<fs::path> files;
  if (fs::is_regular_file(path)) {
    files.push_back(path);
  } else {
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(path))
      if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
  }
  return files;
}

std::string contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " <directory or file>...\n";
    return 2;
  }
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    std::error_code error;
    if (!fs::exists(argv[i], error)) {
      std::cerr << argv[0] << ": no such file or directory: " << argv[i] << "\n";
      return 2;
    }
    const std::vector<fs::path> found = inputs_under(argv[i]);
    files.insert(files.end(), found.begin(), found.end());
  }
  if (files.empty()) {
    std::cerr << argv[0] << ": no inputs in the given paths\n";
    return 2;
  }

  using Clock = std::chrono::steady_clock;
  double slowest_seconds = 0;
  fs::path slowest;
  for (const fs::path& file : files) {
    // Printed before the run, so that the input is named when it crashes or hangs.
    std::cout << "input " << file.string() << std::endl;
    const std::string bytes = contents(file);
    const Clock::time_point start = Clock::now();
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (seconds > slowest_seconds) {
      slowest_seconds = seconds;
      slowest = file;
    }
  }
  std::cout << files.size() << " inputs ran; the slowest took " << slowest_seconds << " s ("
            << slowest.string() << ")\n";
  return 0;
}
