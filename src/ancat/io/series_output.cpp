#include "ancat/io/series_output.hpp"

#include <cmath>
#include <sstream>

#include <hdf5.h>
#include <unistd.h>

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

void write_dataset(hid_t parent, const std::string& name, const std::vector<double>& values,
                   const std::filesystem::path& path) {
  const hsize_t size[1] = {values.size()};
  Handle space(H5Screate_simple(1, size, nullptr), H5Sclose);
  Handle set(
      H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose);
  if (set.get() < 0 ||
      H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    throw core::IoError("cannot write dataset " + name + " to " + path.string());
}

void write_matrix(hid_t parent, const std::string& name, const std::vector<std::vector<double>>& rows,
                  const std::filesystem::path& path) {
  const hsize_t columns = rows.empty() ? 0 : rows.front().size();
  std::vector<double> flat;
  flat.reserve(rows.size() * columns);
  for (const auto& row : rows) flat.insert(flat.end(), row.begin(), row.end());
  const hsize_t size[2] = {rows.size(), columns};
  Handle space(H5Screate_simple(2, size, nullptr), H5Sclose);
  Handle set(
      H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose);
  if (set.get() < 0 || H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, flat.data()) < 0)
    throw core::IoError("cannot write dataset " + name + " to " + path.string());
}

}  // namespace

void write_series_hdf5(const std::filesystem::path& path, const simulation::RunResult& result,
                       double uniform_step_s, const std::vector<double>& cutoffs_hz, int filter_order) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  std::filesystem::path temporary = path;
  temporary += ".tmp." + std::to_string(::getpid());
  {
    Handle file(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (file.get() < 0) throw core::IoError("cannot create " + temporary.string());
    write_dataset(file.get(), "time_s", result.t_s, path);
    for (std::size_t p = 0; p < result.force_N.size(); ++p) {
      const std::string name = "pantograph_" + std::to_string(p);
      Handle group(H5Gcreate2(file.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
      write_dataset(group.get(), "x_m", result.x_m[p], path);
      write_dataset(group.get(), "contact_force_N", result.force_N[p], path);
      write_dataset(group.get(), "head_z_m", result.head_z_m[p], path);
      write_matrix(group.get(), "displacement_m", result.pantograph_displacement_m[p], path);
      const auto [grid, force] = postprocess::resample_uniform(result.t_s, result.force_N[p], uniform_step_s);
      write_dataset(group.get(), "uniform_time_s", grid, path);
      write_dataset(group.get(), "uniform_contact_force_N", force, path);
      for (double cutoff : cutoffs_hz) {
        if (!(cutoff < 0.45 / uniform_step_s) || force.size() < 8) continue;
        std::ostringstream filtered;
        filtered << "uniform_contact_force_" << cutoff << "Hz_N";
        write_dataset(group.get(), filtered.str(),
                      postprocess::lowpass_zero_phase(force, 1.0 / uniform_step_s, cutoff, filter_order), path);
      }
    }
    write_matrix(file.get(), "support_uplift_m", result.support_uplift_m, path);
    write_dataset(file.get(), "uplift_points_x_m", result.uplift_points_x_m, path);
    write_matrix(file.get(), "point_uplift_m", result.point_uplift_m, path);
    write_dataset(file.get(), "slack_droppers",
                  std::vector<double>(result.slack_droppers.begin(), result.slack_droppers.end()), path);
    Handle events(H5Gcreate2(file.get(), "events", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    std::vector<double> which, t, x, separation, penetration;
    for (const auto& e : result.events) {
      which.push_back(static_cast<double>(e.pantograph));
      t.push_back(e.t_s);
      x.push_back(e.x_m);
      separation.push_back(e.separation ? 1.0 : 0.0);
      penetration.push_back(e.penetration_m);
    }
    write_dataset(events.get(), "pantograph", which, path);
    write_dataset(events.get(), "t_s", t, path);
    write_dataset(events.get(), "x_m", x, path);
    write_dataset(events.get(), "separation", separation, path);
    write_dataset(events.get(), "penetration_m", penetration, path);
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw core::IoError("cannot rename into " + path.string());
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
