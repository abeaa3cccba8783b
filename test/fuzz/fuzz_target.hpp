// A fuzz target: LLVMFuzzerTestOneInput takes one input and must neither crash, hang nor let an
// exception out other than the error type its API documents (those are caught inside). The
// same function runs under libFuzzer (scripts/fuzz, clang) and under run_corpus (every
// build: the corpus in test/fuzz/corpus/<target>/ and deterministic mutations of it).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace agri_fuzz {

/// A broken promise of the API under test: abort, so the fuzzer keeps the input.
[[noreturn]] inline void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz: %s\n", what.c_str());
  std::abort();
}

inline void finite(double v, const char* what) {
  if (!std::isfinite(v)) broken(std::string(what) + " is not finite");
}
inline void finite(const std::optional<double>& v, const char* what) {
  if (v) finite(*v, what);
}

/// A temporary file holding the input, for APIs that read a path (removed with the object).
class TempInput {
 public:
  TempInput(const uint8_t* data, size_t size, const char* suffix);
  ~TempInput();
  TempInput(const TempInput&) = delete;
  TempInput& operator=(const TempInput&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace agri_fuzz
