// Fuzz harness: an HDF5 uplift record (`ancat identify` passages given as .h5) through the record
// reader, asking for the columns of examples/identification/passage-5.h5 (issue #15). Also replayed
// under the sanitizers; HDF5's own error stack is silenced, its failures must come back as ancat's
// one-line errors.

#include <hdf5.h>

#include "ancat/io/identify_config.hpp"
#include "fuzz_support.hpp"

namespace {

constexpr std::size_t max_input_bytes = 256 * 1024;

}  // namespace

// A damaged header can make libhdf5 ask for an absurd block; in a release build malloc returns
// NULL and the library fails on it (now in the reading child process: io::read_uplift_record), so
// the sanitizers are told to do the same instead of reporting the request itself.
extern "C" const char* __asan_default_options() { return "allocator_may_return_null=1"; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ancat;
  if (size > max_input_bytes) return 0;
  static const bool quiet = [] { return H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0; }();
  (void)quiet;
  return fuzz::guarded([&] {
    const std::filesystem::path path = fuzz::scratch_folder() / "record.h5";
    fuzz::write_file(path, fuzz::text_of(data, size));
    const identification::UpliftRecord record =
        io::read_uplift_record(path, "time_s", {"contact_SA", "contact_D3", "messenger_D3", "stitch_D1"});
    fuzz::require_finite(record.start_s, "record start");
    if (!(record.sample_rate_hz > 0.0 && std::isfinite(record.sample_rate_hz))) fuzz::finding("bad sample rate");
    for (const auto& [name, values] : record.channels)
      for (double v : values) fuzz::require_finite(v, "record column " + name);
  });
}
