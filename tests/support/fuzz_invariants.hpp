// What every reader's fuzz target asserts: finite results when accepted, a clean refusal if not.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <unistd.h>

#include "common/error.hpp"
#include "common/read_file.hpp"

namespace tl::fuzz {

// libFuzzer reports an abort() with the input that caused it; the line says which invariant.
[[noreturn]] inline void violated(const std::string& what) {
  std::fprintf(stderr, "fuzz invariant violated: %s\n", what.c_str());
  std::abort();
}

inline void require_finite(double v, const std::string& what) {
  if (!std::isfinite(v)) violated(what + " is not finite");
}

template <class Derived>
void require_finite(const Eigen::DenseBase<Derived>& m, const std::string& what) {
  if (!m.derived().allFinite()) violated(what + " is not finite");
}

// A folder of this process's own (several fuzz jobs may run at once), made on first use and
// removed when the fuzzer exits normally (after a finding it stays, with the files it held).
inline const std::filesystem::path& scratch_dir() {
  struct Scratch {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("tl-fuzz-" + std::to_string(static_cast<long>(::getpid())));
    Scratch() { std::filesystem::create_directories(path); }
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Scratch dir;
  return dir.path;
}

// The corpus libFuzzer writes to (the first folder on its command line), for a target that
// makes a seed no file in the tree can be (a notebook, a freshly signed file); none when fuzzing
// without one.
inline std::optional<std::filesystem::path> corpus_dir(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::error_code ec;
    if (argv[i][0] != '-' && std::filesystem::is_directory(argv[i], ec)) return argv[i];
  }
  return std::nullopt;
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

inline void write_bytes(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) violated("cannot write the scratch file " + path.string());
}

inline std::string bytes_of(const std::filesystem::path& path) {
  auto bytes = read_file_if_readable(path);
  if (!bytes) violated(path.string() + " has gone");
  return *bytes;
}

// Runs `read` on input that is in `file` as `original`. It may return (the caller then checks
// what it returned) or throw `Refusal` with a message that names the file; either way the file
// must still hold exactly `original`. Any other exception is a bug in the reader.
template <class Refusal = InputError, class Read>
void read_or_refuse(const std::filesystem::path& file, std::string_view original, Read&& read) {
  try {
    read();
  } catch (const Refusal& e) {
    const std::string message = e.what();
    if (message.find(file.string()) == std::string::npos)
      violated("the refusal does not name " + file.string() + ": " + message);
  } catch (const std::exception& e) {
    violated(std::string("not a clean refusal: ") + e.what());
  } catch (...) {
    violated("not a clean refusal: a non-standard exception");
  }
  if (bytes_of(file) != original) violated(file.string() + " was changed by reading it");
}

}  // namespace tl::fuzz
