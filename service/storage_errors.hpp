// The store's failures as the application layer lets them through to its adapters: a full disk
// (Full), a locked database (Busy), anything else (StorageError). Adapters name them from here,
// not from storage/, so that api/ reaches the store only through service/. Types only.
#pragma once

#include "storage/errors.hpp"

namespace repose::service {

using StorageError = storage::StorageError;
using StorageFull = storage::Full;
using StorageBusy = storage::Busy;

}  // namespace repose::service
