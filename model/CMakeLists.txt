# repose_model: replaced by the owner of model/ with the real library.
add_library(repose_model INTERFACE)
