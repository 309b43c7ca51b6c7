#include "service/datasets.hpp"

#include "service/error.hpp"

namespace repose::service {

StoredRecord store_dataset(App& app, DatasetRecord record, bool replace) {
  const std::string name = record.name;
  if (!replace) {
    auto stored = app.store.datasets().insert(std::move(record));
    if (!stored)
      throw Error(ErrorKind::kConflict,
                  "a dataset named '" + name + "' exists already (?replace=true replaces it)",
                  "name");
    return {*stored, false};
  }
  const storage::DatasetChange change = app.store.datasets().replace(&record);
  if (change == storage::DatasetChange::kReferenced)
    throw Error(
        ErrorKind::kConflict,
        "dataset '" + name + "' cannot be replaced: a stored model extension was found on it",
        "name");
  return {record, change == storage::DatasetChange::kReplaced};
}

std::vector<DatasetRecord> list_datasets(App& app) {
  return app.store.datasets().list();
}

std::optional<DatasetRecord> find_dataset(App& app, const std::string& name) {
  return app.store.datasets().get(name);
}

void delete_dataset(App& app, const std::string& name) {
  const storage::DatasetChange change = app.store.datasets().remove(name);
  if (change == storage::DatasetChange::kNotFound)
    throw Error(ErrorKind::kNotFound, "no dataset named '" + name + "'", "name");
  if (change == storage::DatasetChange::kReferenced)
    throw Error(
        ErrorKind::kConflict,
        "dataset '" + name + "' cannot be deleted: a stored model extension was found on it",
        "name");
}

}  // namespace repose::service
