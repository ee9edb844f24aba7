// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/SettingsSchema.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <type_traits>

namespace oceanrl {
namespace {

using L = SettingsLimits;
using T = SettingType;
using G = SettingGroup;

// A number of one setting type from a number of another (presets write 40 for a double and
// 0.0 for an optional); anything else of the wrong type is a programming error.
template <typename V>
V valueAs(const SettingValue& v) {
  if (const V* p = std::get_if<V>(&v)) return *p;
  if constexpr (std::is_arithmetic_v<V> || std::is_same_v<V, std::optional<double>>) {
    using N = std::conditional_t<std::is_arithmetic_v<V>, V, double>;
    if (std::holds_alternative<int>(v)) return V(static_cast<N>(std::get<int>(v)));
    if (std::holds_alternative<double>(v)) return V(static_cast<N>(std::get<double>(v)));
    if (std::holds_alternative<std::uint64_t>(v))
      return V(static_cast<N>(std::get<std::uint64_t>(v)));
  }
  throw std::invalid_argument("setting value of the wrong type");
}

template <typename F>
constexpr SettingType typeOf() {
  if constexpr (std::is_same_v<F, bool>) return T::Bool;
  if constexpr (std::is_same_v<F, int>) return T::Int;
  if constexpr (std::is_same_v<F, std::uint64_t>) return T::UInt64;
  if constexpr (std::is_same_v<F, double>) return T::Double;
  if constexpr (std::is_same_v<F, std::optional<double>>) return T::OptionalDouble;
  if constexpr (std::is_same_v<F, LonLat>) return T::LonLat;
  if constexpr (std::is_same_v<F, std::string>) return T::String;
  if constexpr (std::is_enum_v<F>) return T::Enum;
}

template <auto Part, auto Field>
SettingValue getField(const RunSettings& s) {
  const auto& f = s.*Part.*Field;
  using F = std::decay_t<decltype(f)>;
  if constexpr (std::is_enum_v<F>)
    return SettingValue(std::in_place_type<int>, static_cast<int>(f));
  else
    return SettingValue(std::in_place_type<F>, f);
}

template <auto Part, auto Field>
void setField(RunSettings& s, const SettingValue& v) {
  auto& f = s.*Part.*Field;
  using F = std::decay_t<decltype(f)>;
  if constexpr (std::is_enum_v<F>)
    f = static_cast<F>(valueAs<int>(v));
  else
    f = valueAs<F>(v);
}

// Builds one descriptor; each method sets one field and returns the builder.
struct S {
  SettingDescriptor d;
  S& unit(const char* u) { return d.unit = u, *this; }
  S& note(const char* n) { return d.note = n, *this; }
  S& group(SettingGroup g) { return d.group = g, *this; }
  S& in(double lo, double hi) { return d.range = {lo, hi}, *this; }
  S& inOpen(double lo, double hi, bool loOpen, bool hiOpen) {
    return d.range = {lo, hi, loOpen, hiOpen}, *this;
  }
  S& above(double lo) { return d.range.min = lo, d.range.minOpen = true, *this; }
  S& atLeast(double lo) { return d.range.min = lo, *this; }
  S& ui(int decimals, double step) { return d.decimals = decimals, d.step = step, *this; }
  S& names(std::vector<std::string> n, std::vector<std::string> l = {}) {
    return d.names = std::move(n), d.labels = std::move(l), *this;
  }
  S& omitUnset() { return d.omitUnset = true, *this; }
  S& choices(std::vector<std::string> c) { return d.choices = std::move(c), *this; }
  S& files(const char* filter, bool several = false) {
    return d.files = filter, d.severalFiles = several, *this;
  }
  S& when(bool (*p)(const RunSettings&)) { return d.applies = p, *this; }
  operator SettingDescriptor() const { return d; }  // NOLINT: the list below reads as data
};

// The part of RunSettings a member belongs to, its config.json section and its group.
template <typename M>
struct MemberOf;
template <typename C, typename F>
struct MemberOf<F C::*> {
  using Part = C;
};
template <typename P>
constexpr auto partOf() {
  if constexpr (std::is_same_v<P, DataSettings>)
    return std::tuple{&RunSettings::data, "data", G::Data};
  else if constexpr (std::is_same_v<P, MissionSettings>)
    return std::tuple{&RunSettings::mission, "mission", G::Mission};
  else if constexpr (std::is_same_v<P, VehicleSettings>)
    return std::tuple{&RunSettings::vehicle, "vehicle", G::Vehicle};
  else if constexpr (std::is_same_v<P, EnvironmentSettings>)
    return std::tuple{&RunSettings::environment, "environment", G::Episode};
  else
    return std::tuple{&RunSettings::learner, "learner", G::Learner};
}

// field<&LearnerSettings::alpha>("alpha", "--alpha A", "alpha", "Step size α", "step size"):
// the config.json key, the option as --help writes it ("" for none), the name in messages,
// the panel's label and the help line.
template <auto Field>
S field(const char* key, const std::string& cli, const char* label, const char* title,
        const char* help) {
  using P = typename MemberOf<decltype(Field)>::Part;
  constexpr auto part = partOf<P>();
  constexpr auto Part = std::get<0>(part);
  using F = std::decay_t<decltype(P{}.*Field)>;
  S s;
  s.d.section = std::get<1>(part);
  s.d.group = std::get<2>(part);
  s.d.key = key;
  const size_t space = cli.find(' ');
  s.d.flag = cli.empty() ? "" : cli.substr(2, space == std::string::npos ? space : space - 2);
  s.d.metavar = space == std::string::npos ? "" : cli.substr(space + 1);
  s.d.label = label;
  s.d.title = title;
  s.d.help = help;
  s.d.type = typeOf<F>();
  s.d.get = &getField<Part, Field>;
  s.d.set = &setField<Part, Field>;
  return s;
}

// --time-range: two members of DataSettings as one [first, last] value.
S timeRange(const char* cli, const char* help) {
  S s = field<&DataSettings::timeRangeFirst>("time_range", cli, "time range", "Time range", help);
  s.d.type = T::IntRange;
  s.d.get = [](const RunSettings& r) {
    return SettingValue(std::pair<int, int>{r.data.timeRangeFirst, r.data.timeRangeLast});
  };
  s.d.set = [](RunSettings& r, const SettingValue& v) {
    std::tie(r.data.timeRangeFirst, r.data.timeRangeLast) = std::get<std::pair<int, int>>(v);
  };
  return s;
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool isInteger(const SettingDescriptor& d) {
  return d.type == T::Int || d.type == T::UInt64 || d.type == T::IntRange;
}

std::string bound(const SettingDescriptor& d, double v) {
  return isInteger(d) ? std::to_string(static_cast<long long>(v)) : num(v);
}

// The valid values in words; `side` < 0: only what the value below the range broke, > 0:
// above it, 0: the whole range.
std::string rangeWords(const SettingDescriptor& d, int side) {
  const SettingRange& r = d.range;
  std::string w;
  if (r.hasMin() && r.hasMax() && !isInteger(d))
    w = std::string("in ") + (r.minOpen ? "(" : "[") + bound(d, r.min) + ", " + bound(d, r.max) +
        (r.maxOpen ? ")" : "]");
  else if (r.hasMin() && r.hasMax() && !r.minOpen && !r.maxOpen)
    w = "between " + bound(d, r.min) + " and " + bound(d, r.max);
  else {
    const std::string lo = r.hasMin() ? (r.minOpen ? "> " : ">= ") + bound(d, r.min) : "";
    const std::string hi = r.hasMax() ? (r.maxOpen ? "< " : "at most ") + bound(d, r.max) : "";
    w = side < 0 ? lo : side > 0 ? hi : lo + (lo.empty() || hi.empty() ? "" : ", ") + hi;
  }
  if (!w.empty() && *d.unit) w += std::string(" ") + d.unit;
  if (!w.empty() && *d.note) w += std::string(" (") + d.note + ")";
  return w;
}

bool notSurface(const RunSettings& s) { return !s.data.surface; }

}  // namespace

bool SettingRange::contains(double v) const {
  return (minOpen ? v > min : v >= min) && (maxOpen ? v < max : v <= max);
}

bool SettingDescriptor::isSet(const SettingValue& v) const {
  if (const auto* s = std::get_if<std::string>(&v)) return !s->empty();
  if (const auto* r = std::get_if<std::pair<int, int>>(&v)) return r->first >= 0;
  if (const auto* o = std::get_if<std::optional<double>>(&v)) return o->has_value();
  return true;
}

const std::vector<SettingDescriptor>& settingsSchema() {
  using DS = DataSettings;
  using MS = MissionSettings;
  using VS = VehicleSettings;
  using ES = EnvironmentSettings;
  using LS = LearnerSettings;
  // One line per setting: field<&member>(key, option, name, panel label, help), then its
  // range, unit and the panel's precision. Numbers are in the order of --help and the panel.
  // clang-format off
  static const std::vector<SettingDescriptor> k{
      field<&DS::path>("path", "--data FILE.nc", "data file", "Data file", "current field; A.nc,B.nc or 'his_*.nc' (quoted): a time series split over files of one grid, joined by time (no gaps or overlaps)"),
      field<&DS::surface>("surface", "--surface", "surface", "Surface", "use the surface layer (the default)"),
      field<&DS::depthMetres>("depth_m", "--depth M", "depth", "Depth", "layer depth below the surface (0 = the surface)").unit("m").atLeast(0).note("positive down").when(notSurface),
      field<&DS::timeIndex>("time_index", "--time-index N", "time index", "Model hour", "model time to use (the start hour of time-varying currents)").atLeast(0),
      timeRange("--time-range A,B", "read only model times A..B (indices, both included; default: the hours the run can reach)").omitUnset(),
      field<&DS::grid>("grid", "--grid FILE.nc", "grid file", "Grid file", "ROMS grid file for a history file without coordinates").omitUnset(),
      field<&MS::start>("start", "--start LON,LAT", "start", "Start lon / lat", "where the vehicle starts, degrees east and north"),
      field<&MS::goal>("goal", "--goal LON,LAT", "goal", "Goal lon / lat", "where it has to go, degrees east and north"),
      field<&MS::goalRadiusFraction>("goal_radius_fraction", "--goal-radius-fraction F", "goal radius fraction", "Goal radius: fraction of start-goal distance", "goal circle radius as a fraction of the start-goal distance (paper Eq. 7, c)").inOpen(0, 1, true, true).ui(3, 0.01),
      field<&MS::goalRadiusMetres>("goal_radius_m", "--goal-radius M", "goal radius", "Goal radius (m, 0 = use fraction)", "goal circle radius in metres; 0 = the fraction of the distance").unit("m").atLeast(0).note("0 = fraction of the distance").ui(0, 100),
      field<&VS::vmax>("vmax_mps", "--vmax V", "vmax", "Top speed vmax", "speed through the water").unit("m/s").above(0).ui(2, 0.1),
      field<&VS::dt>("dt_s", "--dt S", "dt", "Decision step dt", "time per decision step").unit("s").above(0).ui(1, 30),
      field<&VS::turnDegrees>("turn_deg", "--turn DEG", "turn", "Turn angle Δφ", "heading change of a turning action").unit("degrees").inOpen(0, 180, true, false).ui(1, 5),
      field<&VS::rk4Substeps>("rk4_substeps", "--substeps K", "rk4 substeps", "RK4 sub-steps", "RK4 sub-steps per decision step").in(1, 1000),
      field<&VS::headingMode>("heading_mode", "--heading-mode M", "heading mode", "Heading mode", "goal-relative: turns relative to the goal bearing (paper Eq. 2); incremental: to the current heading; route-relative: to the bearing of the next corner of the shortest way through water (the goal where it is in sight)").names({"goal-relative", "incremental", "route-relative"}),
      field<&ES::maxSteps>("max_steps", "--max-steps N", "max steps", "Step limit", "episode step limit").in(1, L::kMaxSteps),
      field<&ES::obstacleRule>("obstacle_rule", "--obstacle R", "obstacle rule", "Obstacle", "what a step into land or out of the region does").names({"stay", "end"}, {"stay in place", "end the episode"}),
      field<&ES::coast>("coast", "--coast C", "coast", "Real coast", "the real shoreline as an obstacle: gshhg (GSHHG at the resolution the cells need, where installed), gshhg:f|h|i|l|c, or none").choices({"gshhg", "gshhg:f", "gshhg:h", "gshhg:i", "gshhg:l", "gshhg:c", "none"}),
      field<&ES::noGo>("no_go", "--no-go FILES", "no-go areas", "No-go areas", "polygons the vehicle must not enter, read by GDAL/OGR (GeoJSON, KML, GeoPackage, Shapefile); A,B for several files").files("No-go areas (*.geojson *.json *.kml *.gpkg *.shp);;All files (*)", true),
      field<&ES::bathymetry>("bathymetry", "--bathymetry FILE.nc", "bathymetry", "Bathymetry", "a bathymetry grid on lon/lat (a GEBCO subset: elevation, or depth positive down): water shallower than the vehicle's depth plus the bottom clearance is an obstacle").files("Bathymetry (*.nc *.nc4 *.grd);;All files (*)"),
      field<&ES::bottomClearanceMetres>("bottom_clearance_m", "--bottom-clearance M", "bottom clearance", "Bottom clearance", "water kept under the vehicle where --bathymetry gives the depth").unit("m").in(0, 11000).ui(1, 1),
      field<&ES::clearanceMetres>("clearance_m", "--clearance M", "clearance", "Clearance", "distance kept from the coast, the model's land and every other obstacle").unit("m").in(0, 100000).ui(0, 50),
      field<&DS::timeVarying>("time_varying", "--time-varying", "time varying", "Currents change with time", "currents change with time, linear between model steps").group(G::Episode),
      field<&DS::pastLastTime>("past_last_time", "--past-last-time R", "past last time", "After the last hour", "what the currents do after the last model time").group(G::Episode).names({"hold", "loop"}, {"hold the last hour", "loop"}),
      field<&LS::episodes>("episodes", "--episodes N", "episodes", "Episodes", "learning episodes").inOpen(0, L::kMaxEpisodes, true, false),
      field<&LS::epsilon>("epsilon", "--epsilon E", "epsilon", "Exploration ε", "exploration rate (of the first episode when annealed)").in(0, 1).ui(3, 0.01),
      field<&LS::epsilonFinal>("epsilon_final", "--epsilon-final E", "final epsilon", "Final ε (annealed)", "anneal epsilon linearly to this by the last episode").in(0, 1).note("leave it out for no annealing").ui(3, 0.01),
      field<&LS::alpha>("alpha", "--alpha A", "alpha", "Step size α", "step size, shared across tilings (of the first episode when annealed)").above(0).ui(4, 0.05),
      field<&LS::alphaFinal>("alpha_final", "--alpha-final A", "final alpha", "Final α (annealed)", "anneal alpha linearly to this by the last episode").above(0).note("leave it out for no annealing").ui(4, 0.01),
      field<&LS::lambda>("lambda", "--lambda L", "lambda", "Trace decay λ", "trace decay").in(0, 1).ui(3, 0.05),
      field<&LS::gamma>("gamma", "--gamma G", "gamma", "Discount γ", "discount").in(0, 1).ui(3, 0.01),
      field<&LS::initialValue>("initial_value", "--initial-value Q", "initial value", "Initial value q₀", "initial action value of every state (100 is optimistic)").ui(1, 10),
      field<&LS::seed>("seed", "--seed S", "seed", "Seed", "random seed, a whole number from 0 to 18446744073709551615"),
      field<&LS::tilings>("tilings", "--tilings N", "tilings", "Tilings", "number of tilings of the tile coder").in(1, L::kMaxTilings),
      field<&LS::tiles>("tiles", "--tiles M", "tiles", "Tiles per dimension", "tiles per dimension of each tiling").in(1, L::kMaxTiles),
      field<&LS::tileHeading>("tile_heading", "--tile-heading", "tile heading", "Tile the heading too", "add heading as a tile-coding dimension"),
      field<&LS::tileTime>("tile_time", "--tile-time", "tile time", "Tile elapsed time", "add elapsed time as a tile-coding dimension"),
      field<&LS::timeTiles>("time_tiles", "--time-tiles K", "time tiles", "Time tiles", "tiles along elapsed time, when it is tiled").in(1, L::kMaxTimeTiles),
      field<&LS::randomStartHour>("random_start_hour", "--random-start-hour", "random start hour", "Random start hours", "with time-varying currents, start every training episode at a random model hour (the greedy path starts at the time index)"),
      field<&LS::tileRegion>("tile_region", "--tile-region R", "tile region", "Tiles cover", "field: tiles over the whole field (the paper); mission: over start, goal and the optimal path, widened by the tile margin").names({"field", "mission"}, {"the whole field", "the mission's region"}),
      field<&LS::tileMargin>("tile_margin", "--tile-margin F", "tile margin", "Tile margin", "how far the mission's tile region reaches past start, goal and the optimal path").in(0, 100).note("times the start-goal distance").ui(2, 0.05),
  };
  // clang-format on
  return k;
}

const SettingDescriptor* findSetting(const std::string& path) {
  for (const SettingDescriptor& d : settingsSchema())
    if (d.path() == path) return &d;
  return nullptr;
}

const std::vector<std::string>& settingSections() {
  static const std::vector<std::string> k = [] {
    std::vector<std::string> v;
    for (const SettingDescriptor& d : settingsSchema())
      if (v.empty() || v.back() != d.section) v.push_back(d.section);
    return v;
  }();
  return k;
}

const char* toString(SettingGroup g) {
  switch (g) {
    case G::Data:
      return "data";
    case G::Mission:
      return "mission";
    case G::Vehicle:
      return "vehicle";
    case G::Episode:
      return "episode";
    case G::Learner:
      return "learner";
  }
  return "";
}

std::string formatSettingValue(const SettingDescriptor& d, const SettingValue& v) {
  switch (d.type) {
    case T::Int:
      return std::to_string(valueAs<int>(v));
    case T::UInt64:
      return std::to_string(valueAs<std::uint64_t>(v));
    case T::Double:
      return num(valueAs<double>(v));
    case T::OptionalDouble: {
      const auto o = valueAs<std::optional<double>>(v);
      return o ? num(*o) : "none";
    }
    case T::Bool:
      return std::get<bool>(v) ? "true" : "false";
    case T::Enum: {
      const int i = valueAs<int>(v);
      return i >= 0 && i < int(d.names.size()) ? d.names[size_t(i)] : std::to_string(i);
    }
    case T::LonLat: {
      const LonLat p = std::get<LonLat>(v);
      return num(p.lon) + "," + num(p.lat);
    }
    case T::IntRange: {
      const auto [first, last] = std::get<std::pair<int, int>>(v);
      return first < 0 ? "none" : std::to_string(first) + "," + std::to_string(last);
    }
    case T::String:
      return std::get<std::string>(v);
  }
  return "";
}

std::string describeRange(const SettingDescriptor& d) { return rangeWords(d, 0); }

std::optional<std::string> settingProblem(const SettingDescriptor& d, const SettingValue& v) {
  const std::string name = d.label;
  if (d.type == T::LonLat) {
    const LonLat p = std::get<LonLat>(v);
    if (kLongitudeRange.contains(p.lon) && kLatitudeRange.contains(p.lat)) return std::nullopt;
    return name + " " + formatSettingValue(d, v) + " is not a valid longitude,latitude";
  }
  double x = 0.0;
  if (d.type == T::Int)
    x = valueAs<int>(v);
  else if (d.type == T::Double)
    x = valueAs<double>(v);
  else if (d.type == T::OptionalDouble && valueAs<std::optional<double>>(v))
    x = *valueAs<std::optional<double>>(v);
  else
    return std::nullopt;
  const bool bounded = d.range.hasMin() || d.range.hasMax();
  if (!bounded) {
    if (d.type == T::Int || std::isfinite(x)) return std::nullopt;
    return name + " must be a finite number";
  }
  if (d.range.contains(x) && (d.type == T::Int || std::isfinite(x))) return std::nullopt;
  // Which bound the value broke; neither for an infinity on an unbounded side.
  const bool below = !(x >= d.range.min) || (d.range.minOpen && x == d.range.min);
  const bool above = !(x <= d.range.max) || (d.range.maxOpen && x == d.range.max);
  const int side = below ? -1 : above && d.range.hasMax() ? 1 : 0;
  return name + " must be " + rangeWords(d, side) + ", got " + formatSettingValue(d, v);
}

}  // namespace oceanrl
