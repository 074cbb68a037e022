#include "planner/io/field_io.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "common/config.hpp"

namespace orchard::planner::io {
namespace {

// A required number whose "missing" error still names the line of the enclosing item.
double number(const common::ConfigReader& item, const std::string& key) {
  if (!item.has(key)) item.fail(key, "is missing (expected a number)");
  return item.require<double>(key);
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
  if (!cfg.has("rows")) cfg.fail("rows", "missing: expected a list of rows");
  const auto rows = cfg.children("rows");
  if (rows.size() < 2) cfg.fail("rows", "at least two rows are needed, found " + std::to_string(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    Row row;
    row.name = "row_" + std::to_string(i);
    rows[i].read("name", row.name);
    if (!rows[i].has("points")) rows[i].fail("points", "missing: expected a list of points");
    const auto pts = rows[i].children("points");
    if (pts.size() < 2) rows[i].fail("points", "a row needs at least two points");
    for (const auto& p : pts) {
      if (f.latlon) {
        const double lat = number(p, "lat"), lon = number(p, "lon");
        if (std::abs(lat) > 90.0) p.fail("lat", "must be within [-90, 90]");
        if (std::abs(lon) > 180.0) p.fail("lon", "must be within [-180, 180]");
        const Eigen::Vector3d e = enu.to_enu({lat, lon, f.datum.height_m});
        row.points_m.emplace_back(e.x(), e.y());
      } else {
        const double x = number(p, "x"), y = number(p, "y");
        if (!std::isfinite(x)) p.fail("x", "must be finite");
        if (!std::isfinite(y)) p.fail("y", "must be finite");
        row.points_m.emplace_back(x, y);
      }
    }
    f.rows.push_back(std::move(row));
  }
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
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << os.str();
    if (!out) throw std::runtime_error(tmp + ": cannot write field file");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace orchard::planner::io
