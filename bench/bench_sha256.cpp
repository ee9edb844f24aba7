// SPDX-License-Identifier: GPL-3.0-or-later
// SHA-256 of a data file: OpenSSL's EVP (what oceanrl uses, io/Sha256) against the plain C++
// implementation it replaced (bench/PortableSha256.h), on the same 100 MiB file read in
// 1 MiB chunks as sha256OfFile does. Run with --benchmark_repetitions=5 for medians.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include "PortableSha256.h"
#include "io/Sha256.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;

constexpr size_t kFileBytes = 100u << 20;

// A 100 MiB file of pseudo-random bytes, made once and removed at exit.
const fs::path& bigFile() {
  static const struct File {
    fs::path path =
        fs::temp_directory_path() / ("oceanrl_bench_sha256_" + std::to_string(::getpid()) + ".bin");
    File() {
      std::vector<char> bytes(kFileBytes);
      std::mt19937_64 rng(42);
      for (size_t i = 0; i + 8 <= bytes.size(); i += 8) {
        const std::uint64_t r = rng();
        std::memcpy(bytes.data() + i, &r, 8);
      }
      std::ofstream(path, std::ios::binary).write(bytes.data(), bytes.size());
    }
    ~File() { fs::remove(path); }
  } file;
  return file.path;
}

template <typename Hash>
std::string digestOfFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  Hash h;
  std::vector<char> chunk(1 << 20);
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    h.update(chunk.data(), static_cast<size_t>(in.gcount()));
  }
  return h.hexDigest();
}

void BM_Sha256File_OpenSslEvp(benchmark::State& state) {
  const fs::path& path = bigFile();
  for (auto _ : state) benchmark::DoNotOptimize(sha256OfFile(path.string()));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * kFileBytes);
}
BENCHMARK(BM_Sha256File_OpenSslEvp)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Sha256File_Portable(benchmark::State& state) {
  const fs::path& path = bigFile();
  for (auto _ : state) benchmark::DoNotOptimize(digestOfFile<bench::PortableSha256>(path));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * kFileBytes);
}
BENCHMARK(BM_Sha256File_Portable)->Unit(benchmark::kMillisecond)->UseRealTime();

// Both give the same digest (checked once, before timing matters).
void BM_Sha256File_SameDigest(benchmark::State& state) {
  const fs::path& path = bigFile();
  for (auto _ : state) {
    if (sha256OfFile(path.string()) != digestOfFile<bench::PortableSha256>(path))
      state.SkipWithError("EVP and portable digests differ");
  }
}
BENCHMARK(BM_Sha256File_SameDigest)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace oceanrl

BENCHMARK_MAIN();
