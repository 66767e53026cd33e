# deploy/k8s and deploy/container, as far as they can be checked with no cluster or container
# engine: rendered (kubectl kustomize, or k8s_check.py's subset), references resolved, the image
# layout installed from this build, the runtime stage's packages known to apt.
# The image holds every program: only a build with every part installs its layout.
if(HOPSWEEP_WITH_PLOTS AND HOPSWEEP_WITH_SECURITY AND HOPSWEEP_WITH_DASHBOARD)
  add_test(NAME deploy.k8s_render
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/k8s_render_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(deploy.k8s_render PROPERTIES LABELS integration)
endif()

# deploy/compose.yaml rendered by docker-compose (no daemon, nothing started). Exit 77: absent.
add_test(NAME deploy.compose_render COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compose_render_test.sh)
set_tests_properties(deploy.compose_render PROPERTIES SKIP_RETURN_CODE 77 LABELS "integration;containers")
