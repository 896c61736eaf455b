#include "appendix_sweep.hpp"

#include "tres/pipeline/run_and_judge.hpp"
#include "tres/sweep/runner.hpp"

namespace tres::report::detail {

AppendixSweep::AppendixSweep(const std::filesystem::path& file) : sweep_(sweep::load_sweep(file)) {
  info_.title = sweep_.base.title;
  info_.sampling = sweep::to_string(sweep_.sampling);
  info_.runs = sweep_.runs;
  info_.fingerprint = sweep::sweep_fingerprint(sweep_);
  const auto& meta = sweep_.base.meta;
  if (meta.is_object() && meta.contains("reference_outcome") && meta["reference_outcome"].is_string()) {
    info_.reference_outcome = meta["reference_outcome"].get<std::string>();
  }
}

std::int64_t AppendixSweep::run(const std::filesystem::path& dir, int jobs,
                                const std::function<void(std::int64_t, std::int64_t)>& progress,
                                std::vector<std::string>& notes) const {
  const pipeline::Judge judge;
  sweep::RunOptions o;
  o.jobs = jobs;
  if (progress) o.progress = [&progress](const sweep::Progress& p) { progress(p.done, p.total); };
  const sweep::RunReport rep = sweep::run_sweep(sweep_, dir, judge, o);
  for (const auto& why : rep.redone) notes.push_back((dir / why).string());
  return rep.computed;
}

}  // namespace tres::report::detail
