// Replays fuzz inputs without libFuzzer: runs a harness's LLVMFuzzerTestOneInput once on every
// file below the folders given, in sorted order. Linked with each tests/fuzz/fuzz_*.cc in the
// builds without RINGTIRE_FUZZ, so that ctest (label fuzz-replay) keeps every seed and every
// found input a regression test of the Release and sanitizer builds:
//
//   fuzz_sweep_spec_replay tests/fuzz/corpus/fuzz_sweep_spec tests/fuzz/regressions/fuzz_sweep_spec
//
// An input that the harness does not accept crashes this process like it crashes the fuzzer (an
// uncaught exception, a sanitizer report); the file is named on stderr before it runs.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FOLDER...  (runs the harness on every file below them)\n",
                 argv[0]);
    return 2;
  }
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const fs::path dir(argv[i]);
    if (!fs::is_directory(dir)) {
      std::fprintf(stderr, "%s: '%s' is not a folder\n", argv[0], argv[i]);
      return 2;
    }
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      if (e.is_regular_file()) files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::fprintf(stderr, "%s: the folders hold no input file\n", argv[0]);
    return 2;
  }
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "%s: cannot read '%s'\n", argv[0], f.c_str());
      return 2;
    }
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in),
                                  std::istreambuf_iterator<char>()};
    std::fprintf(stderr, "running %s (%zu bytes)\n", f.c_str(), bytes.size());
    // A copy of exactly the file's bytes on the heap, as libFuzzer passes it (an overread shows).
    std::vector<std::uint8_t> data(bytes.begin(), bytes.end());
    LLVMFuzzerTestOneInput(data.data(), data.size());
  }
  std::fprintf(stderr, "%s: %zu inputs, all accepted or rejected cleanly\n", argv[0], files.size());
  return 0;
}
