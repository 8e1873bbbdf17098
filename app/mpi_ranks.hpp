// quadtwist CLI — the MPI ranks of a `campaign`
// (docs/campaigns.md#mpi-many-processes-one-machine-or-a-cluster).
//
// Started by a launcher (mpirun, srun: OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_RANK is set), a
// build with MPI opens the plugin module `quadtwist-mpi.so` (app/mpi_plugin.hpp) and joins
// MPI_COMM_WORLD; otherwise the campaign is one rank and MPI is never loaded. The module is
// looked for next to the executable (the build tree), then in the install's library folder
// (`lib/quadtwist/` beside `bin/`).
#pragma once

#include <string>
#include <vector>

struct QuadtwistMpiPlugin;

namespace quadtwist::app {

class MpiRanks {
 public:
  /// Joins MPI when a launcher started the process. Throws InputError (exit 2) when it did but
  /// the module cannot be opened or MPI cannot start, naming the module's path and the reason.
  MpiRanks();
  ~MpiRanks();  ///< MPI_Finalize when joined
  MpiRanks(const MpiRanks&) = delete;
  MpiRanks& operator=(const MpiRanks&) = delete;

  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] bool mpi() const { return mpi_ != nullptr; }

  void barrier() const;
  /// Whether any rank passed true (this rank's value alone without MPI).
  [[nodiscard]] bool any(bool mine) const;
  /// Every rank's lines on rank 0, rank by rank (this rank's lines without MPI; nothing on
  /// the other ranks).
  [[nodiscard]] std::vector<std::string> gather_lines(std::vector<std::string> mine) const;

 private:
  const QuadtwistMpiPlugin* mpi_ = nullptr;
  int size_ = 1, rank_ = 0;
};

/// Where the CLI looks for the MPI module, in order (for messages and tests).
[[nodiscard]] std::vector<std::string> mpi_plugin_candidates();

/// One line for `quadtwist campaign --help`: whether `mpirun` would share the flights among
/// ranks, and the module it would open (or why it could not).
[[nodiscard]] std::string mpi_status();

}  // namespace quadtwist::app
