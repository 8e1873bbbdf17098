// quadtwist CLI — the MPI ranks of a campaign (app/mpi_ranks.hpp): the plugin module opened at
// run time under a launcher only (docs/performance.md#start-up).
#include "mpi_ranks.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "mpi_plugin.hpp"
#include "quadtwist/io/scenario_io.hpp"

namespace quadtwist::app {

namespace fs = std::filesystem;

namespace {

bool launched() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr ||
         std::getenv("PMI_RANK") != nullptr;
}

#ifdef QUADTWIST_HAVE_MPI
/// Opens the first candidate that exists. RTLD_GLOBAL: Open MPI's own components, opened by
/// libmpi in turn, resolve their symbols against it in the global scope.
const QuadtwistMpiPlugin* open_plugin() {
  const std::vector<std::string> candidates = mpi_plugin_candidates();
  std::error_code ec;
  for (const std::string& path : candidates) {
    if (!fs::exists(path, ec)) continue;
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (handle == nullptr) {
      const char* why = ::dlerror();
      throw InputError(path, "",
                       fmt::format("started by an MPI launcher, but the MPI module cannot be "
                                   "loaded: {}",
                                   why != nullptr ? why : "unknown reason"));
    }
    auto entry = reinterpret_cast<QuadtwistMpiPluginEntry>(::dlsym(handle, "quadtwist_mpi_plugin"));
    const QuadtwistMpiPlugin* p = entry != nullptr ? entry() : nullptr;
    if (p == nullptr || p->version != QUADTWIST_MPI_PLUGIN_VERSION) {
      throw InputError(path, "",
                       fmt::format("not a quadtwist MPI module of version {} (rebuild and "
                                   "reinstall quadtwist)",
                                   QUADTWIST_MPI_PLUGIN_VERSION));
    }
    return p;
  }
  std::string where;
  for (std::size_t i = 0; i < candidates.size(); ++i) where += (i ? ", " : "") + candidates[i];
  throw InputError("quadtwist-mpi.so", "",
                   fmt::format("started by an MPI launcher, but the MPI module is in none of {} "
                               "(reinstall quadtwist, or run the campaign without mpirun)",
                               where));
}
#endif

}  // namespace

std::vector<std::string> mpi_plugin_candidates() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path dir = ec ? fs::path(".") : exe.parent_path();
  std::vector<std::string> out{(dir / "quadtwist-mpi.so").string()};
#ifdef QUADTWIST_PLUGIN_RELDIR
  out.push_back((dir / QUADTWIST_PLUGIN_RELDIR / "quadtwist-mpi.so").lexically_normal().string());
#endif
  return out;
}

std::string mpi_status() {
#ifdef QUADTWIST_HAVE_MPI
  std::error_code ec;
  for (const std::string& path : mpi_plugin_candidates()) {
    if (fs::exists(path, ec)) {
      return "MPI: under mpirun or srun the flights are shared among the ranks (module " + path +
             ")";
    }
  }
  return "MPI: built with MPI, but its module quadtwist-mpi.so is not next to this binary nor "
         "installed with it: a campaign under mpirun will stop with exit code 2";
#else
  return "MPI: this build has none (install OpenMPI, Debian libopenmpi-dev, and rebuild): a "
         "campaign runs as one process";
#endif
}

MpiRanks::MpiRanks() {
#ifdef QUADTWIST_HAVE_MPI
  if (!launched()) return;  // a plain `quadtwist campaign` never touches MPI
  const QuadtwistMpiPlugin* p = open_plugin();
  if (const int rc = p->init(&size_, &rank_); rc != 0) {
    throw InputError("mpirun", "", fmt::format("MPI_Init_thread failed with code {}", rc));
  }
  mpi_ = p;
#else
  (void)launched;
#endif
}

MpiRanks::~MpiRanks() {
  if (mpi_ != nullptr) mpi_->finalize();
}

void MpiRanks::barrier() const {
  if (mpi_ != nullptr) mpi_->barrier();
}

bool MpiRanks::any(bool mine) const {
  if (mpi_ == nullptr || size_ == 1) return mine;
  return mpi_->any(mine ? 1 : 0) != 0;
}

std::vector<std::string> MpiRanks::gather_lines(std::vector<std::string> mine) const {
  if (mpi_ == nullptr || size_ == 1) return mine;
  std::string blob;
  for (const std::string& l : mine) blob += l + "\n";
  std::vector<std::string>().swap(mine);
  const int len = static_cast<int>(blob.size());
  std::vector<int> lens(static_cast<std::size_t>(size_)), offs(static_cast<std::size_t>(size_));
  mpi_->gather_int(len, lens.data());
  std::string all;
  if (rank_ == 0) {
    int total = 0;
    for (int i = 0; i < size_; ++i) {
      offs[static_cast<std::size_t>(i)] = total;
      total += lens[static_cast<std::size_t>(i)];
    }
    all.resize(static_cast<std::size_t>(total));
  }
  mpi_->gather_bytes(blob.data(), len, all.data(), lens.data(), offs.data());
  std::vector<std::string> out;
  std::istringstream in(all);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace quadtwist::app
