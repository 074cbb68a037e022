#pragma once
/// Batch mapping: a source of frames through the SLAM pipeline to the map, trajectories, grid
/// and a summary JSON.

#include <nlohmann/json.hpp>

#include <map>
#include <string>

#include "common/atomic_file.hpp"
#include "mapping/app/mapper_config.hpp"
#include "mapping/io/scan_source.hpp"

namespace orchard::mapping::app {

class ScanStore;

struct OfflineOptions {
  std::string out_dir;            ///< written as out_dir.partial, renamed into place at the end
  std::string truth_grid_yaml;    ///< optional map_server YAML of the true grid (IoU)
  bool progress = true;           ///< progress on stderr
  double progress_line_period_s = 0.0;  ///< 0: a terminal bar; > 0: a plain line this often [s]
  long max_frames = 0;            ///< stop after this many frames (0: all)
  /// When the run is not georeferenced (no RTK) and frames carry known poses (KITTI
  /// poses.txt, simulator), place the map by the first frame's pose, so map, trajectory and
  /// grid share the truth's frame. Later poses are never used.
  bool anchor_to_truth = true;
  /// Stage times (frame_time_ms, backend.work_ms) in the CPU time of the thread that ran them
  /// (CLOCK_THREAD_CPUTIME_ID), not the wall: on a shared machine, what the sweep thread spends.
  bool frame_cpu_time = false;
};

/// Writes map.pcd, the trajectories and the grid files of a finished run into out_dir and
/// returns their description {"grid": ..., "outputs": ..., "map_points": n} (with the IoU when a
/// truth grid is given). The grid uses `keyframe_scans` (full scans by keyframe stamp) where
/// given and held, else the keyframes' own (filtered) clouds; the scans are released once the
/// grid is built. Then the map cloud: `result.map_points` as it is when not empty, else built
/// from the keyframes at `output.map_voxel_m` (global_map) into it, so that the grid's scans and
/// the map's voxels are never held at once.
/// Every file names cfg.datum (grid.yaml `datum`, a PCD header comment, a TUM header comment,
/// a `.datum` sidecar for KITTI) and the result gets {"datum": {..., "source": datum_source}}.
nlohmann::json write_products(SlamResult& result, const MapperConfig& cfg,
                              const OfflineOptions& options,
                              ScanStore* keyframe_scans = nullptr,
                              const std::string& datum_source = "site.yaml");

/// The datum a run's outputs are in: the input's own (an LCM log's GNSS_FIX were computed in
/// it, so the map is too), else site.yaml's; `note` says which and whether they disagree.
struct DatumChoice {
  common::Datum datum;
  std::string source;   ///< "log (GNSS_FIX)" or "site.yaml"
  std::string note;     ///< for the log ("" when the log's datum is site.yaml's)
  bool disagrees = false;
};
DatumChoice choose_datum(const std::optional<common::Datum>& from_input, const common::Datum& site);

/// Rewrites every string in `j` naming a file under dir.partial() to its final name.
void publish_paths(nlohmann::json& j, const common::AtomicDir& dir);

/// Runs the mapping and writes into out_dir: map.pcd, trajectory_kitti.txt,
/// trajectory_tum.txt (LiDAR poses), trajectory_base_tum.txt, grid.yaml/.pgm/.gridmap and
/// summary.json. The folder is built as out_dir.partial and renamed into place only when
/// complete, so a killed run never leaves a folder mixing two runs. Returns the summary. Throws
/// std::runtime_error when the source holds no usable frame or an output cannot be written.
nlohmann::json run_offline(io::ScanSource& source, const MapperConfig& cfg,
                           const OfflineOptions& options);

}  // namespace orchard::mapping::app
