#include "ancat/io/series_output.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <sstream>

#include <hdf5.h>

#include "ancat/core/atomic_file.hpp"
#include "ancat/core/error.hpp"
#include "ancat/postprocess/filters.hpp"
#include "ancat/postprocess/resample.hpp"

namespace ancat::io {

namespace {

/// RAII handle for HDF5 identifiers.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void write_array(hid_t parent, const SeriesArray& array, const std::filesystem::path& path) {
  const hsize_t size[2] = {array.matrix ? array.rows : array.values.size(), array.columns};
  Handle space(H5Screate_simple(array.matrix ? 2 : 1, size, nullptr), H5Sclose);
  Handle set(H5Dcreate2(parent, array.name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                        H5P_DEFAULT),
             H5Dclose);
  if (set.get() < 0 ||
      H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, array.values.data()) < 0)
    throw core::IoError("cannot write dataset " + array.name + " to " + path.string());
}

SeriesArray matrix(std::string group, std::string name, const std::vector<std::vector<double>>& rows) {
  SeriesArray array{std::move(group), std::move(name), {}, true, rows.size(), rows.empty() ? 0 : rows.front().size()};
  for (const auto& row : rows) array.values.insert(array.values.end(), row.begin(), row.end());
  return array;
}

}  // namespace

std::vector<SeriesArray> run_series(const simulation::RunResult& result, double uniform_step_s,
                                    const std::vector<double>& cutoffs_hz, int filter_order) {
  std::vector<SeriesArray> arrays;
  arrays.push_back({"", "time_s", result.t_s});
  for (std::size_t p = 0; p < result.force_N.size(); ++p) {
    const std::string group = "pantograph_" + std::to_string(p);
    arrays.push_back({group, "x_m", result.x_m[p]});
    arrays.push_back({group, "contact_force_N", result.force_N[p]});
    arrays.push_back({group, "head_z_m", result.head_z_m[p]});
    arrays.push_back(matrix(group, "displacement_m", result.pantograph_displacement_m[p]));
    const auto [grid, force] = postprocess::resample_uniform(result.t_s, result.force_N[p], uniform_step_s);
    arrays.push_back({group, "uniform_time_s", grid});
    arrays.push_back({group, "uniform_contact_force_N", force});
    for (double cutoff : cutoffs_hz) {
      if (!(cutoff < 0.45 / uniform_step_s) || force.size() < 8) continue;
      std::ostringstream filtered;
      filtered << "uniform_contact_force_" << cutoff << "Hz_N";
      arrays.push_back({group, filtered.str(),
                        postprocess::lowpass_zero_phase(force, 1.0 / uniform_step_s, cutoff, filter_order)});
    }
  }
  arrays.push_back(matrix("", "support_uplift_m", result.support_uplift_m));
  arrays.push_back({"", "uplift_points_x_m", result.uplift_points_x_m});
  arrays.push_back(matrix("", "point_uplift_m", result.point_uplift_m));
  arrays.push_back(
      {"", "slack_droppers", std::vector<double>(result.slack_droppers.begin(), result.slack_droppers.end())});
  std::vector<double> which, t, x, separation, penetration;
  for (const auto& e : result.events) {
    which.push_back(static_cast<double>(e.pantograph));
    t.push_back(e.t_s);
    x.push_back(e.x_m);
    separation.push_back(e.separation ? 1.0 : 0.0);
    penetration.push_back(e.penetration_m);
  }
  arrays.push_back({"events", "pantograph", which});
  arrays.push_back({"events", "t_s", t});
  arrays.push_back({"events", "x_m", x});
  arrays.push_back({"events", "separation", separation});
  arrays.push_back({"events", "penetration_m", penetration});
  return arrays;
}

void write_series_hdf5(const std::filesystem::path& path, const simulation::RunResult& result,
                       double uniform_step_s, const std::vector<double>& cutoffs_hz, int filter_order) {
  const std::vector<SeriesArray> arrays = run_series(result, uniform_step_s, cutoffs_hz, filter_order);
  // The file is built in memory (HDF5's core driver, no backing store) and written with
  // write_file_atomically: a full disk or an unwritable folder is one IoError naming the path, and
  // no half-written file is left — HDF5 writing to disk itself would leave its own state broken
  // after a failed write (issue #15 item 4).
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by us
  std::vector<char> image;
  {
    Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (access.get() < 0 || H5Pset_fapl_core(access.get(), 1 << 20, 0) < 0)
      throw core::IoError("cannot set up the HDF5 image of " + path.string());
    Handle file(H5Fcreate(path.filename().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), H5Fclose);
    if (file.get() < 0) throw core::IoError("cannot create the HDF5 image of " + path.string());
    {
      std::map<std::string, std::unique_ptr<Handle>> groups;  // created in file order
      for (const SeriesArray& array : arrays) {
        hid_t parent = file.get();
        if (!array.group.empty()) {
          auto& group = groups[array.group];
          if (!group)
            group = std::make_unique<Handle>(
                H5Gcreate2(file.get(), array.group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
          parent = group->get();
        }
        write_array(parent, array, path);
      }
    }
    if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0) throw core::IoError("cannot finish the HDF5 image of " + path.string());
    const ssize_t size = H5Fget_file_image(file.get(), nullptr, 0);
    if (size <= 0) throw core::IoError("cannot read back the HDF5 image of " + path.string());
    image.resize(static_cast<std::size_t>(size));
    if (H5Fget_file_image(file.get(), image.data(), image.size()) != size)
      throw core::IoError("cannot read back the HDF5 image of " + path.string());
  }
  core::write_file_atomically(path, std::string_view(image.data(), image.size()));
}

void write_series_csv(const std::filesystem::path& path, const simulation::RunResult& result) {
  std::ostringstream out;
  out.precision(10);
  out << "t_s";
  for (std::size_t p = 0; p < result.force_N.size(); ++p) out << ",x_m_" << p << ",contact_force_N_" << p;
  out << ",slack_droppers\n";
  for (std::size_t i = 0; i < result.t_s.size(); ++i) {
    out << result.t_s[i];
    for (std::size_t p = 0; p < result.force_N.size(); ++p)
      out << ',' << result.x_m[p][i] << ',' << result.force_N[p][i];
    out << ',' << result.slack_droppers[i] << '\n';
  }
  core::write_file_atomically(path, out.str());
}

}  // namespace ancat::io
