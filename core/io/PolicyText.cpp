// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/PolicyText.h"

#include <filesystem>
#include <vector>

#include "Errors.h"

namespace oceanrl {

void putPolicyText(netCDF::NcGroup& nc, const std::string& name, const std::string& text) {
  if (text.size() <= kMaxTextAttributeBytes) {
    nc.putAtt(name, text);
    return;
  }
  const netCDF::NcDim length = nc.addDim(name + "_length", text.size());
  netCDF::NcVar var = nc.addVar(name, netCDF::ncChar, length);
  var.putAtt("long_name", name + " (text too long for an attribute)");
  var.putVar(text.data());
}

std::optional<std::string> policyText(const netCDF::NcGroup& nc, const std::string& name,
                                      const std::string& path) {
  const auto atts = nc.getAtts();
  if (const auto it = atts.find(name); it != atts.end()) {
    if (it->second.getType() != netCDF::ncChar && it->second.getType() != netCDF::ncString)
      throw DataError(path + ": policy file's global attribute " + name + " must be text");
    std::string s;
    it->second.getValues(s);
    return s;
  }
  const netCDF::NcVar var = nc.getVar(name);
  if (var.isNull()) return std::nullopt;
  if (var.getType() != netCDF::ncChar || var.getDimCount() != 1)
    throw DataError(path + ": policy file's variable " + name + " must be one line of text");
  const size_t size = var.getDim(0).getSize();
  if (size > kMaxPolicyTextBytes)
    throw DataError(path + ": policy file's variable " + name + " holds " + std::to_string(size) +
                    " characters; at most " + std::to_string(kMaxPolicyTextBytes) + " are read");
  std::vector<char> text(size);
  if (size > 0) var.getVar(text.data());
  return std::string(text.begin(), text.end());
}

std::string sourceFileNames(const std::string& originPath) {
  // A series' origin lists its files separated by ", " (ocean/FileSeries).
  std::string names;
  size_t at = 0;
  while (at <= originPath.size()) {
    size_t end = originPath.find(", ", at);
    if (end == std::string::npos) end = originPath.size();
    names += (names.empty() ? "" : ", ") +
             std::filesystem::path(originPath.substr(at, end - at)).filename().string();
    at = end + 2;
  }
  return names;
}

}  // namespace oceanrl
