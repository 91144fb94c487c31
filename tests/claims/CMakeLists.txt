# The claims library (stages/lib/claims/): the verdict rules, tolerances and degrees of freedom,
# profile distances against closed forms, and every claim on small families built in memory with
# known verdicts.
add_test_suite(test_claims test_claims.cpp test_claims_v4.cpp)
target_link_libraries(test_claims PRIVATE granular_claims)
