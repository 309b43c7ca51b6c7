# repose_storage: replaced by the owner of storage/ with the real library.
add_library(repose_storage INTERFACE)
