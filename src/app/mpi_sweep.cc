#include "app/mpi_sweep.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#ifdef AFCIS_WITH_MPI
#include <mpi.h>
#endif

#include <nlohmann/json.hpp>

#include "app/sweep_command.h"
#include "app/sweep_spec.h"

namespace afcis {

#ifdef AFCIS_WITH_MPI
namespace {

enum Tag { kReady = 1, kWork = 2, kResult = 3, kStop = 4 };

std::string Encode(const std::vector<EvaluationRow>& rows) {
  nlohmann::json j = nlohmann::json::array();
  for (const EvaluationRow& r : rows)
    j.push_back({r.idx, r.start, r.parameters, std::isnan(r.objective) ? nlohmann::json() : nlohmann::json(r.objective),
                 r.feasible, r.diverged, r.metrics});
  return j.dump();
}

std::vector<EvaluationRow> Decode(const std::string& text) {
  std::vector<EvaluationRow> rows;
  for (const auto& e : nlohmann::json::parse(text))
    rows.push_back({e[0].get<long>(), e[1].get<int>(), e[2].get<std::string>(),
                    e[3].is_null() ? std::nan("") : e[3].get<double>(), e[4].get<bool>(), e[5].get<bool>(),
                    e[6].get<std::string>()});
  return rows;
}

std::string ReceiveString(int source, int tag, MPI_Status* status) {
  MPI_Probe(source, tag, MPI_COMM_WORLD, status);
  int count = 0;
  MPI_Get_count(status, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status->MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

}  // namespace

MpiSession::MpiSession(int* argc, char*** argv) {
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMI_SIZE") && !std::getenv("PMIX_RANK")) return;
  MPI_Init(argc, argv);
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  if (active_) MPI_Finalize();
}

void MpiSession::Abort(int code) const {
  if (active_) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

ChunkRunner MpiChunkRunner() {
  return [](const std::vector<std::vector<long>>& chunks,
            const std::function<std::vector<EvaluationRow>(const std::vector<long>&)>&,
            const std::function<void(std::vector<EvaluationRow>)>& store) {
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    std::size_t next = 0;
    int active = size - 1;
    while (active > 0) {
      MPI_Status status;
      MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
      const int worker = status.MPI_SOURCE;
      if (status.MPI_TAG == kResult) {
        store(Decode(ReceiveString(worker, kResult, &status)));
      } else {
        MPI_Recv(nullptr, 0, MPI_CHAR, worker, kReady, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      }
      if (next < chunks.size()) {
        const std::vector<long>& chunk = chunks[next++];
        MPI_Send(chunk.data(), static_cast<int>(chunk.size()), MPI_LONG, worker, kWork, MPI_COMM_WORLD);
      } else {
        MPI_Send(nullptr, 0, MPI_LONG, worker, kStop, MPI_COMM_WORLD);
        --active;
      }
    }
  };
}

void RunSweepWorker(const Study& study) {
  const SweepSpec spec = ReadSweepSpec(study);
  const std::vector<std::vector<double>> points = DesignPoints(spec.design, spec.variables);
  MPI_Send(nullptr, 0, MPI_CHAR, 0, kReady, MPI_COMM_WORLD);
  for (;;) {
    MPI_Status status;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    int count = 0;
    MPI_Get_count(&status, MPI_LONG, &count);
    std::vector<long> chunk(static_cast<std::size_t>(count));
    MPI_Recv(chunk.data(), count, MPI_LONG, 0, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kStop) return;
    std::vector<EvaluationRow> rows;
    for (long i : chunk) rows.push_back(EvaluateSweepPoint(study, spec, points.at(i), i));
    const std::string text = Encode(rows);
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD);
  }
}

#else  // without MPI: one process, and the session is a no-op.

MpiSession::MpiSession(int*, char***) {}
MpiSession::~MpiSession() = default;
void MpiSession::Abort(int code) const { std::exit(code); }
ChunkRunner MpiChunkRunner() { return {}; }
void RunSweepWorker(const Study&) { throw std::logic_error("afcis was built without MPI"); }

#endif

}  // namespace afcis
