// The driver of a fuzz target in every build (GCC, no libFuzzer): runs each file of the corpus
// through LLVMFuzzerTestOneInput, then --mutations N mutated copies of each (bytes flipped,
// inserted, deleted, repeated, the input cut), from a fixed seed so that a finding can be run
// again. A broken promise aborts inside the target; an exception that gets out is one too.
//   fuzz_<target> [--mutations N] [--seed S] FILE_OR_FOLDER...
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "fuzz_target.hpp"

namespace {

std::vector<uint8_t> readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(f), {});
}

void mutate(std::vector<uint8_t>& in, std::mt19937_64& rng) {
  static const uint8_t interesting[] = {0,   1,   0x7F, 0x80, 0xFF, '0', '9', '-', '.', ',',
                                        '*', '$', '#',  '\n', '\r', ' ', 'e', ':', '"', '{'};
  auto pick = [&](size_t n) { return static_cast<size_t>(rng() % std::max<size_t>(1, n)); };
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    switch (rng() % 6) {
      case 0:
        if (!in.empty()) in[pick(in.size())] ^= static_cast<uint8_t>(1u << (rng() % 8));
        break;
      case 1:
        in.insert(in.begin() + static_cast<long>(pick(in.size() + 1)),
                  interesting[pick(sizeof interesting)]);
        break;
      case 2:
        if (!in.empty()) in.erase(in.begin() + static_cast<long>(pick(in.size())));
        break;
      case 3:
        in.resize(pick(in.size() + 1));
        break;
      case 4:
        if (!in.empty()) in[pick(in.size())] = interesting[pick(sizeof interesting)];
        break;
      default:
        if (!in.empty() && in.size() < 65536) {  // a chunk repeated
          const size_t a = pick(in.size()), n = 1 + pick(std::min<size_t>(64, in.size() - a));
          const std::vector<uint8_t> chunk(in.begin() + static_cast<long>(a),
                                           in.begin() + static_cast<long>(a + n));
          in.insert(in.begin() + static_cast<long>(pick(in.size() + 1)), chunk.begin(),
                    chunk.end());
        }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  long mutations = 0;
  unsigned long long seed = 1;
  std::vector<std::string> files;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--mutations" && k + 1 < argc) {
      mutations = std::stol(argv[++k]);
    } else if (a == "--seed" && k + 1 < argc) {
      seed = std::stoull(argv[++k]);
    } else if (std::filesystem::is_directory(a)) {
      for (const auto& e : std::filesystem::directory_iterator(a))
        if (e.is_regular_file()) files.push_back(e.path().string());
    } else if (std::filesystem::is_regular_file(a)) {
      files.push_back(a);
    } else {
      std::cerr << argv[0] << ": " << a << ": no such file or folder\n";
      return 2;
    }
  }
  if (files.empty()) {
    std::cerr << "usage: " << argv[0] << " [--mutations N] [--seed S] FILE_OR_FOLDER...\n";
    return 2;
  }
  std::sort(files.begin(), files.end());
  long runs = 0;
  for (const std::string& f : files) {
    const std::vector<uint8_t> original = readFile(f);
    std::mt19937_64 rng(seed ^
                        std::hash<std::string>{}(std::filesystem::path(f).filename().string()));
    for (long m = 0; m <= mutations; ++m) {
      std::vector<uint8_t> in = original;
      if (m > 0) mutate(in, rng);
      try {
        LLVMFuzzerTestOneInput(in.data(), in.size());
      } catch (const std::exception& e) {
        const std::string kept =
            (std::filesystem::temp_directory_path() /
             (std::filesystem::path(argv[0]).filename().string() + "-failure.bin"))
                .string();
        std::ofstream(kept, std::ios::binary)
            .write(reinterpret_cast<const char*>(in.data()),
                   static_cast<std::streamsize>(in.size()));
        std::cerr << argv[0] << ": " << f << ", mutation " << m << " (seed " << seed
                  << "): an exception got out: " << e.what() << " (the input: " << kept << ")\n";
        return 1;
      }
      ++runs;
    }
  }
  std::cout << argv[0] << ": " << files.size() << " corpus inputs, " << runs
            << " runs, no finding\n";
  return 0;
}
