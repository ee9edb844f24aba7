// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <netcdf>
#include <optional>
#include <string>

namespace oceanrl {

// Text metadata of a policy file (config_json, source_data_file, history). HDF5 keeps an
// attribute in its object's header, at most 64 KiB, and the file names of a long series (and
// the config naming them) are longer: a training of 720 files would be lost to that limit.
// Text up to kMaxTextAttributeBytes is a global attribute, as CF tools show it; longer text is
// a char variable of the same name over the dimension NAME_length, which holds any length.
inline constexpr size_t kMaxTextAttributeBytes = 16384;
// The most text a policy's char variable may hold when read back (a crafted length is
// refused before allocating).
inline constexpr size_t kMaxPolicyTextBytes = 64ull << 20;

void putPolicyText(netCDF::NcGroup& nc, const std::string& name, const std::string& text);

// The global text attribute NAME, else the char variable NAME; nullopt when neither exists.
// DataError naming `path` for one of another type or shape, or longer than
// kMaxPolicyTextBytes.
std::optional<std::string> policyText(const netCDF::NcGroup& nc, const std::string& name,
                                      const std::string& path);

// "a.nc" for one file, "a.nc, b.nc, ..." for a series: the file names (no folders) of the
// files a field was read from (FieldOrigin::path).
std::string sourceFileNames(const std::string& originPath);

}  // namespace oceanrl
