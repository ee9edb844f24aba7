// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/IsolatedOceanReader.h"

#include <utility>

#include "ocean/IsolatedRead.h"

namespace oceanrl {

namespace {

// A FlowField as bytes and back, through its public interface (the test
// IsolatedRead.EveryBundledFileGivesTheSameFieldAsInProcess compares every bundled file's
// field read both ways, member by member).
void writeField(ResultWriter& out, const FlowField& f) {
  out.value(f.nx());
  out.value(f.ny());
  out.value(f.nt());
  for (const double v : {f.x0(), f.y0(), f.dx(), f.dy()}) out.value(v);
  out.value(f.projection());
  const std::size_t nodes = std::size_t(f.nx()) * std::size_t(f.ny());
  out.span(f.uvData(), 2 * nodes * std::size_t(f.nt()));
  out.span(f.waterData(), nodes);
  std::vector<std::uint8_t> noData;
  for (int j = 0; j < f.ny(); ++j)
    for (int i = 0; i < f.nx(); ++i)
      if (f.nodeKind(j, i) == FlowField::NodeKind::NoData) {
        if (noData.empty()) noData.assign(nodes, 0);
        noData[std::size_t(j) * f.nx() + i] = 1;
      }
  out.array(noData);
  out.array(f.times());
  out.value(f.firstTimeIndex());
  const FieldOrigin& o = f.origin();
  for (const std::string* s : {&o.path, &o.family, &o.uVariable, &o.vVariable, &o.verticalLabel})
    out.text(*s);
  out.value(o.depthMetres);
  out.value(o.surface);
}

FlowField readField(ResultReader& in) {
  const int nx = in.value<int>(), ny = in.value<int>(), nt = in.value<int>();
  double geometry[4];
  for (double& v : geometry) v = in.value<double>();
  const auto projection = in.value<LocalProjection>();
  FlowField f(nx, ny, nt, geometry[0], geometry[1], geometry[2], geometry[3], projection);
  const std::size_t nodes = std::size_t(nx) * std::size_t(ny);
  in.spanInto(&f.u(0, 0, 0), 2 * nodes * std::size_t(nt));
  std::vector<std::uint8_t> water(nodes);
  in.spanInto(water.data(), nodes);
  const auto noData = in.array<std::uint8_t>();
  if (!noData.empty() && noData.size() != nodes)
    throw std::runtime_error("the reading process returned an inconsistent field");
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t k = std::size_t(j) * nx + i;
      f.setWaterNode(j, i, water[k] != 0);
      if (!noData.empty() && noData[k]) f.setNoDataNode(j, i, true);
    }
  auto times = in.array<double>();
  if (times.size() != std::size_t(nt))
    throw std::runtime_error("the reading process returned an inconsistent field");
  f.setTimes(std::move(times));
  f.setFirstTimeIndex(in.value<int>());
  FieldOrigin o;
  for (std::string* s : {&o.path, &o.family, &o.uVariable, &o.vVariable, &o.verticalLabel})
    *s = in.text();
  o.depthMetres = in.value<double>();
  o.surface = in.value<bool>();
  f.setOrigin(std::move(o));
  return f;
}

void writeInfo(ResultWriter& out, const DatasetInfo& d) {
  for (const std::string* s : {&d.path, &d.family, &d.uVariable, &d.vVariable, &d.velocityFrame,
                               &d.verticalKind, &d.depthNote, &d.timeUnits, &d.calendar})
    out.text(*s);
  out.value(d.nativeNx);
  out.value(d.nativeNy);
  for (const double v : {d.lonMin, d.lonMax, d.latMin, d.latMax}) out.value(v);
  out.array(d.levels);
  out.value(d.depthInterpolation);
  out.value(d.deepestMetres);
  out.array(d.times);
  out.texts(d.notes);
}

DatasetInfo readInfo(ResultReader& in) {
  DatasetInfo d;
  for (std::string* s : {&d.path, &d.family, &d.uVariable, &d.vVariable, &d.velocityFrame,
                         &d.verticalKind, &d.depthNote, &d.timeUnits, &d.calendar})
    *s = in.text();
  d.nativeNx = in.value<int>();
  d.nativeNy = in.value<int>();
  for (double* v : {&d.lonMin, &d.lonMax, &d.latMin, &d.latMax}) *v = in.value<double>();
  d.levels = in.array<double>();
  d.depthInterpolation = in.value<bool>();
  d.deepestMetres = in.value<double>();
  d.times = in.array<double>();
  d.notes = in.texts();
  return d;
}

// The name a failure of the child gives: the file, and its grid file when there is one.
std::string nameOf(const std::string& path, const std::string& gridPath) {
  return gridPath.empty() ? path : path + " (with the grid file " + gridPath + ")";
}

}  // namespace

IsolatedOceanReader::IsolatedOceanReader(std::string path, std::string gridPath)
    : path_(std::move(path)), gridPath_(std::move(gridPath)) {
  info_ = isolatedRead<DatasetInfo>(
      nameOf(path_, gridPath_), [&] { return openOceanFileHere(path_, gridPath_)->info(); },
      writeInfo, readInfo);
}

FlowField IsolatedOceanReader::read(const SliceRequest& request) const {
  return readIsolated(path_, gridPath_, request);
}

FlowField readIsolated(const std::string& path, const std::string& gridPath,
                       const SliceRequest& request) {
  return isolatedRead<FlowField>(
      nameOf(path, gridPath), [&] { return openOceanFileHere(path, gridPath)->read(request); },
      writeField, readField);
}

}  // namespace oceanrl
