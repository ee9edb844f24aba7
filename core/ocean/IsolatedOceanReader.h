// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <string>

#include "ocean/OceanReader.h"

namespace oceanrl {

// The in-process reader of one file (no series, no child process): the family's reader,
// GridReader or RomsReader, as openOceanFile chose it before reads were isolated. Only the
// child process of a read (and builds without one) calls it.
std::unique_ptr<OceanReader> openOceanFileHere(const std::string& path,
                                               const std::string& gridPath);

// One file opened and read in child processes (ocean/IsolatedRead.h): the constructor opens
// it in a child and keeps what info() says; every read() opens it again in a child and
// brings the FlowField back through shared memory.
class IsolatedOceanReader : public OceanReader {
 public:
  IsolatedOceanReader(std::string path, std::string gridPath);
  DatasetInfo info() const override { return info_; }
  FlowField read(const SliceRequest& request) const override;

 private:
  std::string path_, gridPath_;
  DatasetInfo info_;
};

// Opens `path` (with `gridPath`) and reads `request` in one child process.
FlowField readIsolated(const std::string& path, const std::string& gridPath,
                       const SliceRequest& request);

}  // namespace oceanrl
