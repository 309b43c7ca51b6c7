#include "service/results.hpp"

namespace repose::service {

ResultPage list_results(App& app, const std::string& preset, std::int64_t limit,
                        std::int64_t offset, std::optional<std::int64_t> after_id) {
  ResultPage page;
  // One beyond the page says whether another page follows.
  page.results = app.store.results().list(preset, limit + 1, offset, after_id);
  if (static_cast<std::int64_t>(page.results.size()) > limit) {
    page.results.pop_back();
    if (!page.results.empty()) page.next_after_id = page.results.back().id;
  }
  page.total = count_results(app, preset);
  return page;
}

std::int64_t count_results(App& app, const std::string& preset) {
  return app.store.results().count(preset);
}

Imported import_results(App& app, const std::string& preset, std::vector<RestoredRun> restorable,
                        std::vector<ResultRecord> plain) {
  std::vector<RestoredRun> all = std::move(restorable);
  const std::size_t n_restorable = all.size();
  for (auto& r : plain) all.push_back({std::nullopt, std::move(r)});
  const auto stored = app.store.jobs().restore_done(all);
  Imported out;
  for (std::size_t i = 0; i < stored.size(); ++i) {
    if (stored[i]) out.ids.push_back(*stored[i]);
    if (i < n_restorable) (stored[i] ? out.restored_jobs : out.already_present) += 1;
  }
  if (app.hooks.results_landed && !out.ids.empty()) app.hooks.results_landed(preset);
  return out;
}

}  // namespace repose::service
