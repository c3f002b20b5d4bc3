# Install and reuse (see the README's Install section): the install tree with a consumer project
# built against it, and the Debian package installed with apt and walked. Both need the whole
# build (cmake --install / cpack install every installed target); run them after `cmake --build`.
add_test(NAME install.consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_SOURCE_DIR} ${CMAKE_CXX_COMPILER})
set_tests_properties(install.consumer PROPERTIES TIMEOUT 900 LABELS install)

# Installs and removes the system package `biped`: needs root (fails otherwise; `ctest -LE root`
# leaves it out).
add_test(NAME install.deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${CMAKE_BINARY_DIR}
                                  ${CMAKE_SOURCE_DIR})
set_tests_properties(install.deb PROPERTIES TIMEOUT 900 LABELS "install;root"
                                            RESOURCE_LOCK biped_system_package)
