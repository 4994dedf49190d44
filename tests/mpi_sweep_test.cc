// A sweep spread over MPI ranks with mpirun gives the same points.csv as one
// process on one thread.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_support.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;

using cli_test::Slurp;

TEST(MpiSweep, TwoRanksGiveTheSamePointsAsOneThread) {
#ifndef AFCIS_WITH_MPI
  GTEST_SKIP() << "built without MPI";
#else
  ASSERT_EQ(std::system("command -v mpirun > /dev/null"), 0) << "MPI build but no mpirun (openmpi-bin)";
  const fs::path dir = cli_test::FreshDir("mpi");
  std::ofstream(dir / "s.toml") << "[study]\nname = \"mpi_sweep\"\nkind = \"sweep\"\n[simulation]\nduration = 2.0\n"
                                   "[sweep]\nmethod = \"sobol\"\nsamples = 30\nchunk = 4\n"
                                   "[[sweep.variables]]\npath = \"controller.mass_estimate\"\nlower = 150.0\nupper = 430.0\n"
                                   "[[sweep.variables]]\npath = \"shaper.frequency\"\nlower = 0.9\nupper = 1.7\n"
                                   "[[sweep.variables]]\npath = \"shaper.type\"\nvalues = [\"zv\", \"zvdd\"]\n";
  const std::string bin = AFCIS_BINARY;
  const std::string common = " run " + (dir / "s.toml").string() + " --quiet --results " + (dir / "r").string();
  // OpenMPI refuses root unless told; CI runs as root on 2 cores.
  const std::string mpi = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 ";
  ASSERT_EQ(std::system((mpi + bin + common + " --out " + (dir / "mpi").string() + " > " + (dir / "mpi.log").string() + " 2>&1").c_str()), 0)
      << Slurp(dir / "mpi.log");
  ASSERT_EQ(std::system((bin + common + " --jobs 1 --out " + (dir / "one").string()).c_str()), 0);
  const std::string points = Slurp(dir / "one/points.csv");
  EXPECT_EQ(std::count(points.begin(), points.end(), '\n'), 31);
  EXPECT_EQ(Slurp(dir / "mpi/points.csv"), points);
#endif
}

}  // namespace
}  // namespace afcis
