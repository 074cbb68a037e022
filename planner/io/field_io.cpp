#include "planner/io/field_io.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/config.hpp"

namespace orchard::planner::io {
namespace {

// A required number whose "missing" error still names the line of the enclosing item.
double number(const common::ConfigReader& item, const std::string& key) {
  if (!item.has(key)) item.fail(key, "is missing (expected a number)");
  return item.require<double>(key);
}

Eigen::Vector2d point_m(const common::ConfigReader& p, bool latlon, const common::LocalEnu& enu,
                        double height_m) {
  if (latlon) {
    const double lat = number(p, "lat"), lon = number(p, "lon");
    if (std::abs(lat) > 90.0) p.fail("lat", "must be within [-90, 90]");
    if (std::abs(lon) > 180.0) p.fail("lon", "must be within [-180, 180]");
    const Eigen::Vector3d e = enu.to_enu({lat, lon, height_m});
    return {e.x(), e.y()};
  }
  return {number(p, "x"), number(p, "y")};  // the reader refuses non-finite numbers
}

/// Refuses a second row with the same name or id, naming the first.
void check_unique(const common::ConfigReader& row, std::size_t index, const std::string& key,
                  const std::string& value, std::map<std::string, std::size_t>& seen) {
  const auto [it, fresh] = seen.emplace(value, index);
  if (!fresh) {
    row.fail(key, "duplicate row " + key + " '" + value + "' (also rows[" +
                      std::to_string(it->second) + "])");
  }
}

FieldFile parse(const common::ConfigReader& cfg) {
  FieldFile f;
  std::string frame = "enu";
  cfg.read("frame", frame);
  if (frame != "enu" && frame != "latlon") cfg.fail("frame", "expected 'enu' or 'latlon', got '" + frame + "'");
  f.latlon = frame == "latlon";
  const common::ConfigReader datum = cfg.section("datum");
  datum.read("latitude_deg", f.datum.latitude_deg, -90.0, 90.0);
  datum.read("longitude_deg", f.datum.longitude_deg, -180.0, 180.0);
  datum.read("height_m", f.datum.height_m);
  if (f.latlon && !cfg.has("datum")) cfg.fail("datum", "a latlon field needs a datum");
  const common::LocalEnu enu(f.datum);
  cfg.read("row_spacing_m", f.row_spacing_m, 0.0, 1000.0);
  cfg.read("headland_m", f.headland_m, 0.0, 10000.0);
  cfg.read("canopy_width_m", f.canopy_width_m, 0.0, 100.0);
  for (const auto& p : cfg.children("boundary")) {
    f.boundary_m.push_back(point_m(p, f.latlon, enu, f.datum.height_m));
  }
  if (!cfg.has("rows")) cfg.fail("rows", "missing: expected a list of rows");
  const auto rows = cfg.children("rows");
  if (rows.size() < 2) cfg.fail("rows", "at least two rows are needed, found " + std::to_string(rows.size()));
  std::map<std::string, std::size_t> names, ids;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    Row row;
    row.name = "row_" + std::to_string(i);
    rows[i].read("name", row.name);
    check_unique(rows[i], i, "name", row.name, names);
    if (rows[i].has("id")) {
      int id = 0;
      rows[i].read("id", id, 0, 1'000'000);
      check_unique(rows[i], i, "id", std::to_string(id), ids);
    }
    if (!rows[i].has("points")) rows[i].fail("points", "missing: expected a list of points");
    const auto pts = rows[i].children("points");
    if (pts.size() < 2) rows[i].fail("points", "a row needs at least two points");
    for (const auto& p : pts) row.points_m.push_back(point_m(p, f.latlon, enu, f.datum.height_m));
    f.rows.push_back(std::move(row));
  }
  cfg.reject_unknown_keys();  // a misspelt key would otherwise be silently ignored
  return f;
}

}  // namespace

FieldFile read_field_yaml(const std::string& path) { return parse(common::ConfigReader::from_file(path)); }

FieldFile parse_field_yaml(const std::string& text, const std::string& source_name) {
  return parse(common::ConfigReader::from_string(text, source_name));
}

void write_field_yaml(const std::string& path, const std::vector<Row>& rows, const common::Datum& datum) {
  std::ostringstream os;
  os << std::setprecision(12);
  os << "frame: enu\ndatum: {latitude_deg: " << datum.latitude_deg << ", longitude_deg: "
     << datum.longitude_deg << ", height_m: " << datum.height_m << "}\nrows:\n";
  for (const Row& r : rows) {
    os << "  - name: " << r.name << "\n    points:\n";
    for (const auto& p : r.points_m) os << "      - {x: " << p.x() << ", y: " << p.y() << "}\n";
  }
  common::write_file_atomically(path, os.str());
}

}  // namespace orchard::planner::io
