// SPDX-License-Identifier: GPL-3.0-or-later
// Loading a user's model output at its real size: a 1000 x 1000 regular grid with 48 hourly
// float u/v fields (384 MB of currents), written to a temporary folder at run time.
// For each configuration a child process loads the field three times; the parent reports
// the median load time (with min and max) and the child's peak resident set size.
//
//   bench_large_file [--nx N] [--ny N] [--hours H] [--keep DIR]
//
// Configurations: a one-hour run (what `oceanrl train` reads for --time-index 0), a
// time-varying run of 12 hours, and every hour of the file.
#include <netcdf.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "ocean/OceanReader.h"
#include "sim/RunData.h"

namespace fs = std::filesystem;
using namespace oceanrl;

namespace {

void check(int status, const char* what) {
  if (status != NC_NOERR) {
    std::fprintf(stderr, "bench_large_file: %s: %s\n", what, nc_strerror(status));
    std::exit(1);
  }
}

// A CF regular grid: lon(lon), lat(lat), time(time), u/v(time, lat, lon) float.
void writeLargeFile(const std::string& path, int nx, int ny, int hours) {
  int nc = 0, dims[3], lonV, latV, timeV, uV, vV;
  check(nc_create(path.c_str(), NC_CLOBBER | NC_64BIT_OFFSET, &nc), "create");
  check(nc_def_dim(nc, "time", NC_UNLIMITED, &dims[0]), "dim");
  check(nc_def_dim(nc, "lat", ny, &dims[1]), "dim");
  check(nc_def_dim(nc, "lon", nx, &dims[2]), "dim");
  check(nc_def_var(nc, "time", NC_DOUBLE, 1, &dims[0], &timeV), "var");
  check(nc_def_var(nc, "lat", NC_DOUBLE, 1, &dims[1], &latV), "var");
  check(nc_def_var(nc, "lon", NC_DOUBLE, 1, &dims[2], &lonV), "var");
  check(nc_def_var(nc, "u", NC_FLOAT, 3, dims, &uV), "var");
  check(nc_def_var(nc, "v", NC_FLOAT, 3, dims, &vV), "var");
  const char* tu = "hours since 2022-01-01 00:00:00";
  check(nc_put_att_text(nc, timeV, "units", std::strlen(tu), tu), "att");
  check(nc_put_att_text(nc, lonV, "units", 12, "degrees_east"), "att");
  check(nc_put_att_text(nc, latV, "units", 13, "degrees_north"), "att");
  check(nc_enddef(nc), "enddef");
  std::vector<double> lon(nx), lat(ny);
  for (int i = 0; i < nx; ++i) lon[i] = -120.0 + 0.005 * i;
  for (int j = 0; j < ny; ++j) lat[j] = 33.0 + 0.005 * j;
  check(nc_put_var_double(nc, lonV, lon.data()), "lon");
  check(nc_put_var_double(nc, latV, lat.data()), "lat");
  std::vector<float> u(static_cast<size_t>(nx) * ny), v(u.size());
  for (int t = 0; t < hours; ++t) {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const size_t k = static_cast<size_t>(j) * nx + i;
        u[k] = static_cast<float>(0.3 * std::sin(0.01 * i + 0.1 * t));
        v[k] = static_cast<float>(0.2 * std::cos(0.013 * j - 0.1 * t));
      }
    const size_t start[3] = {static_cast<size_t>(t), 0, 0};
    const size_t count[3] = {1, static_cast<size_t>(ny), static_cast<size_t>(nx)};
    const double hour = t;
    const size_t one = 1, at = static_cast<size_t>(t);
    check(nc_put_vara_double(nc, timeV, &at, &one, &hour), "time");
    check(nc_put_vara_float(nc, uV, start, count, u.data()), "u");
    check(nc_put_vara_float(nc, vV, start, count, v.data()), "v");
  }
  check(nc_close(nc), "close");
}

RunSettings settingsFor(const std::string& config) {
  RunSettings s;
  s.data.timeIndex = 0;
  s.data.timeVarying = false;
  if (config == "twelve-hours") {
    s.data.timeVarying = true;
    s.vehicle.dt = 300.0;
    s.environment.maxSteps = 132;  // 11 h of vehicle time: hours 0..11 plus one
  }
  return s;
}

// Child: load three times, print "seconds seconds seconds times maxrss_kB".
int child(const std::string& path, const std::string& config) {
  std::vector<double> seconds;
  int nt = 0;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    std::shared_ptr<const FlowField> field;
    if (config == "all-hours") {
      SliceRequest all;
      all.timeIndex = std::nullopt;
      field = std::make_shared<const FlowField>(loadFlowField(path, all));
    } else {
      field = loadRunField(settingsFor(config), path);
    }
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    nt = field->nt();
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("%.6f %.6f %.6f %d %ld\n", seconds[0], seconds[1], seconds[2], nt, usage.ru_maxrss);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int nx = 1000, ny = 1000, hours = 48;
  std::string keep;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--child" && a + 2 < argc) return child(argv[a + 1], argv[a + 2]);
    if (arg == "--nx" && a + 1 < argc) nx = std::atoi(argv[++a]);
    if (arg == "--ny" && a + 1 < argc) ny = std::atoi(argv[++a]);
    if (arg == "--hours" && a + 1 < argc) hours = std::atoi(argv[++a]);
    if (arg == "--keep" && a + 1 < argc) keep = argv[++a];
  }
  const fs::path dir =
      keep.empty() ? fs::temp_directory_path() / ("oceanrl_bench_large_" + std::to_string(getpid()))
                   : fs::path(keep);
  fs::create_directories(dir);
  const std::string path = (dir / "large.nc").string();
  if (!fs::exists(path)) writeLargeFile(path, nx, ny, hours);
  std::printf("file %s: %d x %d x %d hours, %.0f MB\n", path.c_str(), nx, ny, hours,
              static_cast<double>(fs::file_size(path)) / 1e6);
  std::printf("%-14s %6s %10s %10s %10s %12s\n", "config", "times", "median_s", "min_s", "max_s",
              "peak_rss_MB");
  for (const char* config : {"one-hour", "twelve-hours", "all-hours"}) {
    int pipeFd[2];
    if (pipe(pipeFd) != 0) return 1;
    const pid_t pid = fork();
    if (pid == 0) {
      dup2(pipeFd[1], STDOUT_FILENO);
      close(pipeFd[0]);
      execl("/proc/self/exe", argv[0], "--child", path.c_str(), config, nullptr);
      _exit(127);
    }
    close(pipeFd[1]);
    std::string out;
    char buf[256];
    ssize_t n;
    while ((n = read(pipeFd[0], buf, sizeof buf)) > 0) out.append(buf, static_cast<size_t>(n));
    close(pipeFd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    double s[3];
    int nt = 0;
    long rss = 0;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 ||
        std::sscanf(out.c_str(), "%lf %lf %lf %d %ld", &s[0], &s[1], &s[2], &nt, &rss) != 5) {
      std::printf("%-14s failed: %s\n", config, out.c_str());
      continue;
    }
    std::sort(s, s + 3);
    std::printf("%-14s %6d %10.3f %10.3f %10.3f %12.1f\n", config, nt, s[1], s[0], s[2],
                rss / 1024.0);
  }
  if (keep.empty()) fs::remove_all(dir);
  return 0;
}
