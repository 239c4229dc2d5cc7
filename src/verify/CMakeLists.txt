# Verification (paper §9): the BRep against its mesh, per-shell checks, conservation balances.
target_sources(meshbrep PRIVATE
  verify.cpp
  shell_checks.cpp
  conservation.cpp
  surface_distance.cpp
)
