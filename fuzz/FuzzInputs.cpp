// SPDX-License-Identifier: GPL-3.0-or-later
#include "FuzzInputs.h"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "Args.h"
#include "CommonOptions.h"
#include "experiments/Sweep.h"
#include "io/ConfigJson.h"
#include "io/PolicyFile.h"
#include "ocean/DatasetReport.h"
#include "ocean/NcVariable.h"
#include "ocean/OceanReader.h"
#include "sim/Environment.h"

namespace oceanrl::fuzz {
namespace {

std::string_view bytesOf(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Uses every value of a field a reader returned, so a wrong size or index is an error the
// sanitizers see, and checks the invariants FlowField promises its users.
void touchField(const FlowField& field) {
  if (field.nx() < 2 || field.ny() < 2 || field.nt() < 1)
    throw std::logic_error("reader returned a field of " + std::to_string(field.nx()) + " x " +
                           std::to_string(field.ny()) + " x " + std::to_string(field.nt()));
  if (field.times().size() != static_cast<size_t>(field.nt()))
    throw std::logic_error("reader returned a field whose times do not match nt");
  for (size_t k = 1; k < field.times().size(); ++k)
    if (!(field.times()[k] > field.times()[k - 1]))
      throw std::logic_error("reader returned times that do not increase");
  double sum = 0;
  for (int t = 0; t < field.nt(); ++t)
    for (int j = 0; j < field.ny(); ++j)
      for (int i = 0; i < field.nx(); ++i)
        if (field.waterNode(j, i)) sum += field.u(t, j, i) + field.v(t, j, i);
  const double x = 0.5 * (field.xMin() + field.xMax()), y = 0.5 * (field.yMin() + field.yMax());
  const Vec2 v = field.velocity(x, y, 0);
  volatile double sink = sum + v.x + v.y + field.isWater(x, y);
  (void)sink;
}

// A per-process file under /dev/shm (memory, not disk) holding `bytes`, for the entry
// points that take a path; removed when the process ends.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& stem) {
    std::error_code ec;
    const std::filesystem::path dir = std::filesystem::is_directory("/dev/shm", ec)
                                          ? "/dev/shm"
                                          : std::filesystem::temp_directory_path();
    path_ = (dir / ("oceanrl-fuzz-" + std::to_string(::getpid()) + "-" + stem)).string();
  }
  ~ScratchFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  const std::string& write(std::string_view bytes) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("cannot write the scratch file " + path_);
    return path_;
  }

 private:
  std::string path_;
};

}  // namespace

bool netcdfHeaderOnly() {
  static const bool only = [] {
    const char* mode = std::getenv("OCEANRL_FUZZ_NETCDF_MODE");
    return mode != nullptr && std::string_view(mode) == "header";
  }();
  return only;
}

void netcdfInput(const std::uint8_t* data, std::size_t size) {
  const std::string name = "fuzz-input.nc";
  const InMemoryNetcdfFile memory(name, bytesOf(data, size));
  const auto reader = openOceanFile(name);
  const DatasetInfo info = reader->info();
  if (netcdfHeaderOnly()) return;
  SliceRequest first;
  first.timeIndex = 0;
  std::optional<FlowField> field;
  try {
    field = reader->read(first);
    touchField(*field);
    (void)describeDataset(info, *field);
  } catch (const DataError&) {
  }
  if (info.times.size() <= 4) {  // every time, when that is cheap enough to fuzz
    SliceRequest all;
    all.timeIndex = std::nullopt;
    try {
      touchField(reader->read(all));
    } catch (const DataError&) {
    }
  }
  if (info.depthInterpolation) {
    SliceRequest deep;
    deep.surface = false;
    deep.depthMetres = 5.0;
    deep.timeIndex = 0;
    touchField(reader->read(deep));
  }
}

void policyInput(const std::uint8_t* data, std::size_t size) {
  const std::string name = "fuzz-policy.nc";
  const InMemoryNetcdfFile memory(name, bytesOf(data, size));
  const PolicyData policy = readPolicyFile(name);
  const TileCoder coder = policy.makeCoder();
  double state[TileCoder::kMaxDims] = {};
  for (int k = 0; k < coder.numDimensions(); ++k)
    state[k] = 0.5 * (policy.dimensions[k].lo + policy.dimensions[k].hi);
  std::vector<int> features(static_cast<size_t>(coder.numTilings()));
  coder.activeFeatures(state, features.data());
  double q = 0;
  for (const int f : features)
    for (int a = 0; a < policy.numActions; ++a)
      q += policy.weights.at(static_cast<size_t>(f) * policy.numActions + a);
  volatile double sink = q;
  (void)sink;
}

void configInput(const std::uint8_t* data, std::size_t size) {
  static ScratchFile scratch("config.json");
  const RunSettings settings = settingsFromJson(readJsonFile(scratch.write(bytesOf(data, size))));
  (void)settings.validate();
  (void)settingsToJson(settings).dump();
}

void studyInput(const std::uint8_t* data, std::size_t size) {
  static ScratchFile scratch("study.json");
  SweepPlan plan = SweepPlan::fromJson(readJsonFile(scratch.write(bytesOf(data, size))));
  for (const SweepPoint& p : plan.points()) (void)plan.runsOfPoint(p.index);
  plan.overrideSeeds(1);
  plan.overrideEpisodes(10);
  for (const SweepRunSpec& r : plan.runs()) (void)r.settings.validate();
}

void commandLineInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words{"oceanrl", "train"};
  std::string_view rest = bytesOf(data, size);
  while (!rest.empty()) {
    const size_t end = rest.find('\n');
    words.emplace_back(rest.substr(0, end));
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
  }
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  // The parsing half of `oceanrl train` (app/cmd_train.cpp), in its order.
  std::set<std::string> values = cli::runValueOptions();
  values.insert({"out", "init-policy", "waypoint-spacing"});
  std::set<std::string> switches = cli::runSwitches();
  switches.insert({"overwrite", "quiet", "help", "plots"});
  const cli::Args args(static_cast<int>(words.size()), argv.data(), 2, values, switches);
  if (!args.positional().empty())
    throw cli::UsageError("unexpected argument '" + args.positional().front() + "'");
  RunSettings settings;
  cli::applyDataOptions(args, &settings);
  cli::applyRunOptions(args, &settings);
  (void)settings.validate();
  (void)args.number("waypoint-spacing", 1000.0);
  (void)settingsToJson(settings).dump();
}

const std::vector<Target>& targets() {
  static const std::vector<Target> k{{"netcdf", netcdfInput},
                                     {"policy", policyInput},
                                     {"config", configInput},
                                     {"study", studyInput},
                                     {"cli", commandLineInput}};
  return k;
}

bool isCleanRefusal() {
  try {
    throw;
  } catch (const DataError&) {
    return true;
  } catch (const SettingsError&) {
    return true;
  } catch (const cli::UsageError&) {
    return true;
  } catch (...) {
    return false;
  }
}

}  // namespace oceanrl::fuzz
