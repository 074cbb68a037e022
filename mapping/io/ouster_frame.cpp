#include "mapping/io/ouster_frame.hpp"

#include <algorithm>
#include <stdexcept>

namespace orchard::mapping::io {
namespace {

std::size_t idx(int row, int col, int cols) {
  return static_cast<std::size_t>(row) * static_cast<std::size_t>(cols) +
         static_cast<std::size_t>(col);
}

/// Ouster's documented default shifts for firmware that does not report them.
std::vector<int> default_shift(int rows, int cols) {
  const int step = cols / 512 * 3;  // 512: 9/6/3/0, 1024: 18/12/6/0, 2048: 36/24/12/0
  std::vector<int> s(static_cast<std::size_t>(rows));
  for (int u = 0; u < rows; ++u) s[static_cast<std::size_t>(u)] = step * (3 - u % 4);
  return s;
}

}  // namespace

template <class T>
std::vector<T> destagger(const std::vector<T>& image, int rows, int cols,
                         const std::vector<int>& shift) {
  if (rows <= 0 || cols <= 0 || image.size() != idx(rows, 0, cols) ||
      shift.size() != static_cast<std::size_t>(rows)) {
    throw std::invalid_argument("destagger: image or shift list does not match rows x cols");
  }
  std::vector<T> out(image.size());
  for (int u = 0; u < rows; ++u) {
    const int s = ((shift[static_cast<std::size_t>(u)] % cols) + cols) % cols;
    for (int v = 0; v < cols; ++v) out[idx(u, (v + s) % cols, cols)] = image[idx(u, v, cols)];
  }
  return out;
}
template std::vector<std::uint32_t> destagger(const std::vector<std::uint32_t>&, int, int,
                                              const std::vector<int>&);
template std::vector<std::uint16_t> destagger(const std::vector<std::uint16_t>&, int, int,
                                              const std::vector<int>&);

int OusterFrame::returning_pixels() const {
  return static_cast<int>(std::count_if(range_mm.begin(), range_mm.end(),
                                        [](std::uint32_t r) { return r > 0; }));
}

std::uint64_t OusterFrame::first_timestamp_ns() const {
  std::uint64_t first = 0;
  for (std::size_t v = 0; v < column_timestamp_ns.size(); ++v) {
    if (column_received[v] && (first == 0 || column_timestamp_ns[v] < first)) {
      first = column_timestamp_ns[v];
    }
  }
  return first;
}

OusterFrameAssembler::OusterFrameAssembler(const common::OusterMetadata& meta)
    : meta_(meta), format_(packet_format(meta)) {
  const int rows = format_.pixels_per_column;
  const int cols = meta_.columns_per_frame;
  if (cols <= 0 || cols % format_.columns_per_packet != 0) {
    throw std::invalid_argument(meta_.source + ": columns_per_frame " + std::to_string(cols) +
                                " is not a multiple of columns_per_packet " +
                                std::to_string(format_.columns_per_packet));
  }
  lut_ = make_xyz_lut(meta_, rows, cols);
  shift_ = meta_.pixel_shift_by_row.empty() ? default_shift(rows, cols) : meta_.pixel_shift_by_row;
  if (static_cast<int>(shift_.size()) != rows) {
    throw std::invalid_argument(meta_.source + ": pixel_shift_by_row has " +
                                std::to_string(shift_.size()) + " entries, expected " +
                                std::to_string(rows));
  }
  for (int v = 0; v < cols; ++v) columns_expected_ += in_window(v) ? 1 : 0;
}

bool OusterFrameAssembler::in_window(int column) const {
  const auto [first, last] = meta_.column_window;
  if (first <= last) return column >= first && column <= last;
  return column >= first || column <= last;  // window wraps through column 0
}

void OusterFrameAssembler::start_frame(std::int64_t frame_id) {
  const int rows = format_.pixels_per_column;
  const int cols = meta_.columns_per_frame;
  OusterFrame f;
  f.frame_id = frame_id;
  f.rows = rows;
  f.cols = cols;
  f.range_mm.assign(idx(rows, 0, cols), 0);
  f.reflectivity.assign(f.range_mm.size(), 0);
  f.signal.assign(f.range_mm.size(), 0);
  f.nir.assign(f.range_mm.size(), 0);
  f.column_timestamp_ns.assign(static_cast<std::size_t>(cols), 0);
  f.column_received.assign(static_cast<std::size_t>(cols), 0);
  f.columns_expected = columns_expected_;
  f.packets_expected = (columns_expected_ + format_.columns_per_packet - 1) /
                       format_.columns_per_packet;
  current_ = std::move(f);
}

std::optional<OusterFrame> OusterFrameAssembler::add_packet(const std::uint8_t* data,
                                                            std::size_t size) {
  if (size != format_.packet_bytes()) {
    ++stats_.packets_wrong_size;
    stats_.last_wrong_size = static_cast<std::int64_t>(size);
    return std::nullopt;
  }
  ++stats_.packets;
  std::optional<OusterFrame> done;
  bool counted = false;
  for (int c = 0; c < format_.columns_per_packet; ++c) {
    const OusterColumnHeader h = read_column_header(format_, data, c);
    if (!h.valid) {
      ++stats_.columns_invalid;
      continue;
    }
    if (h.measurement_id >= meta_.columns_per_frame) {
      ++stats_.columns_bad_id;
      continue;
    }
    if (!current_ || current_->frame_id != h.frame_id) {
      if (current_ && current_->columns_received > 0) done = flush();
      start_frame(h.frame_id);
      counted = false;
    }
    OusterFrame& f = *current_;
    if (!counted) {
      ++f.packets_received;
      counted = true;
    }
    const int v = h.measurement_id;
    if (!f.column_received[static_cast<std::size_t>(v)] && in_window(v)) ++f.columns_received;
    f.column_received[static_cast<std::size_t>(v)] = 1;
    f.column_timestamp_ns[static_cast<std::size_t>(v)] = h.timestamp_ns;
    for (int u = 0; u < f.rows; ++u) {
      const OusterPixel p = read_pixel(format_, data, c, u);
      const std::size_t i = idx(u, v, f.cols);
      f.range_mm[i] = p.range_mm;
      f.reflectivity[i] = p.reflectivity;
      f.signal[i] = p.signal;
      f.nir[i] = p.nir;
    }
  }
  return done;
}

std::optional<OusterFrame> OusterFrameAssembler::flush() {
  if (!current_ || current_->columns_received == 0) {
    current_.reset();
    return std::nullopt;
  }
  OusterFrame f = std::move(*current_);
  current_.reset();
  ++stats_.frames;
  if (!f.complete()) ++stats_.frames_incomplete;
  return f;
}

LidarFrame OusterFrameAssembler::to_scan(const OusterFrame& f) const {
  LidarFrame s;
  s.index = f.frame_id;
  s.sensor = meta_.prod_line.empty() ? "ouster" : meta_.prod_line;
  s.rows = f.rows;
  s.cols = f.cols;
  const std::uint64_t t0 = f.first_timestamp_ns();
  s.utime_us = static_cast<std::int64_t>(t0 / 1000);
  const std::size_t n = static_cast<std::size_t>(f.returning_pixels());
  s.points_m.reserve(n);
  s.intensity.reserve(n);
  s.ring.reserve(n);
  s.col.reserve(n);
  s.time_offset_s.reserve(n);
  for (int u = 0; u < f.rows; ++u) {
    const int shift = ((shift_[static_cast<std::size_t>(u)] % f.cols) + f.cols) % f.cols;
    for (int v = 0; v < f.cols; ++v) {
      const std::size_t i = idx(u, v, f.cols);
      if (f.range_mm[i] == 0) continue;
      const float r_m = static_cast<float>(f.range_mm[i]) * 1e-3f;
      s.points_m.push_back(lut_.direction[i] * r_m + lut_.offset_m[i]);
      s.intensity.push_back(static_cast<float>(f.reflectivity[i]));
      s.ring.push_back(static_cast<std::int16_t>(u));
      s.col.push_back((v + shift) % f.cols);
      const std::uint64_t ts = f.column_timestamp_ns[static_cast<std::size_t>(v)];
      s.time_offset_s.push_back(ts >= t0 ? static_cast<float>(static_cast<double>(ts - t0) * 1e-9)
                                         : 0.0f);
    }
  }
  return s;
}

}  // namespace orchard::mapping::io
