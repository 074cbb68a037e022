#include "firmware_host/drivers/gnss_fix.hpp"

#include <cmath>

namespace orchard::firmware {

int64_t days_from_civil(int year, int month, int day) {
  // H. Hinnant's algorithm.
  const int y = year - (month <= 2 ? 1 : 0);
  const int era = (y >= 0 ? y : y - 399) / 400;
  const int yoe = y - era * 400;
  const int doy = (153 * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
  const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return static_cast<int64_t>(era) * 146097 + doe - 719468;
}

GnssFixBuilder::GnssFixBuilder(const common::Datum& datum,
                               std::optional<double> site_geoid_separation_m)
    : enu_(datum), datum_height_m_(datum.height_m), site_geoid_separation_m_(site_geoid_separation_m) {}

void GnssFixBuilder::apply_position(const GgaSentence& g, int64_t now_ns) {
  fix_.position_time_ns = now_ns;
  fix_.quality = g.quality;
  fix_.satellites = g.satellites;
  fix_.hdop = g.hdop;
  fix_.age_of_corrections_s = g.age_of_corrections_s;
  fix_.position_valid = g.position_valid && g.quality > 0;
  if (g.time.valid && have_date_) {
    fix_.gnss_utime_us = day_utime_us_ + static_cast<int64_t>(std::llround(g.time.seconds_of_day * 1e6));
  }
  if (!fix_.position_valid) return;
  fix_.latitude_deg = g.latitude_deg;
  fix_.longitude_deg = g.longitude_deg;
  if (!g.altitude_valid) {
    fix_.height_source = HeightSource::kNone;
    fix_.height_m = 0.0;
  } else if (g.geoid_separation_valid) {
    fix_.height_source = HeightSource::kEllipsoidal;
    fix_.height_m = g.height_m();
  } else if (site_geoid_separation_m_) {
    fix_.height_source = HeightSource::kEllipsoidalSite;
    fix_.height_m = g.altitude_msl_m + *site_geoid_separation_m_;
  } else {
    fix_.height_source = HeightSource::kOrthometric;
    fix_.height_m = g.altitude_msl_m;
  }
  // Without a height the horizontal position is still sound: project at the datum's height
  // (a 30 m height error moves east/north by under 0.5 mm per 100 m from the datum).
  const double h = fix_.height_source == HeightSource::kNone ? datum_height_m_ : fix_.height_m;
  const Eigen::Vector3d enu = enu_.to_enu(common::Geodetic{g.latitude_deg, g.longitude_deg, h});
  fix_.east_m = enu.x();
  fix_.north_m = enu.y();
  fix_.up_m = enu.z();
}

bool GnssFixBuilder::apply(const NmeaSentence& sentence, int64_t now_ns) {
  bool publish = false;
  if (const auto* g = std::get_if<GgaSentence>(&sentence)) {
    apply_position(*g, now_ns);
    publish = true;
  } else if (const auto* n = std::get_if<GnsSentence>(&sentence)) {
    apply_position(*n, now_ns);
    publish = true;
  } else if (const auto* r = std::get_if<RmcSentence>(&sentence)) {
    if (r->date_valid) {
      have_date_ = true;
      day_utime_us_ = days_from_civil(r->year, r->month, r->day) * 86'400'000'000LL;
    }
    if (r->valid && r->speed_valid) {
      fix_.velocity_valid = true;
      fix_.speed_mps = r->speed_mps;
      if (r->course_valid) fix_.course_true_deg = r->course_true_deg;
    }
  } else if (const auto* v = std::get_if<VtgSentence>(&sentence)) {
    if (v->speed_valid) {
      fix_.velocity_valid = true;
      fix_.speed_mps = v->speed_mps;
      if (v->course_valid) fix_.course_true_deg = v->course_true_deg;
    }
  } else if (const auto* s = std::get_if<GstSentence>(&sentence)) {
    fix_.gst_valid = s->std_valid;
    fix_.std_north_m = s->std_latitude_m;
    fix_.std_east_m = s->std_longitude_m;
    fix_.std_up_m = s->std_altitude_m;
  } else if (const auto* h = std::get_if<HeadingSentence>(&sentence)) {
    if (h->valid) {
      fix_.heading_valid = true;
      fix_.heading_true_deg = h->heading_true_deg;
      fix_.heading_time_ns = now_ns;
      publish = true;
    }
  }
  if (publish) ++fix_.seq;
  return publish;
}

}  // namespace orchard::firmware
