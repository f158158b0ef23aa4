# The generic continuation engine (prefix cont_). Knows nothing about vesicles:
# it must never include a vesflow header.  Compiled once (position-independent)
# into an object library; libcont.a (target cont, what the tests link) and
# libcont.so (target cont_shared) are made from the same objects.
# Every source is listed: a new file is added here on purpose.
set(CONT_SOURCES
    src/cont_codim1.c
    src/cont_codim2.c
    src/cont_codim2_sys.c
    src/cont_csc.c
    src/cont_curve.c
    src/cont_curve2_chain.c
    src/cont_dense.c
    src/cont_eig.c
    src/cont_eigs.c
    src/cont_equilibrium.c
    src/cont_fold_curve.c
    src/cont_hopf_curve.c
    src/cont_io.c
    src/cont_newton.c
    src/cont_normal_form.c
    src/cont_po_basis.c
    src/cont_po_branch.c
    src/cont_po_branch_run.c
    src/cont_po_colloc.c
    src/cont_po_floquet.c
    src/cont_po_io.c
    src/cont_po_law.c
    src/cont_po_ode.c
    src/cont_po_shoot.c
    src/cont_po_sparse.c
    src/cont_problem.c
    src/cont_splu.c
    src/cont_status.c
    src/cont_tsv.c)
add_library(cont_obj OBJECT ${CONT_SOURCES})
set_target_properties(cont_obj PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(cont_obj PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                    PRIVATE ${VESFLOW_UMFPACK_INCLUDE_DIR})
target_link_libraries(cont_obj PRIVATE vesflow_dep::cont)

set(cont_iface $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(cont STATIC $<TARGET_OBJECTS:cont_obj>)
target_include_directories(cont PUBLIC ${cont_iface})
target_link_libraries(cont PUBLIC vesflow_dep::cont)
set_target_properties(cont PROPERTIES EXPORT_NAME cont_static)

add_library(cont_shared SHARED $<TARGET_OBJECTS:cont_obj>)
target_include_directories(cont_shared PUBLIC ${cont_iface})
target_link_libraries(cont_shared PRIVATE vesflow_dep::cont)
set_target_properties(cont_shared PROPERTIES OUTPUT_NAME cont EXPORT_NAME cont
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# The names an installed package gives (find_package(vesflow)), here too.
add_library(vesflow::cont ALIAS cont_shared)
add_library(vesflow::cont_static ALIAS cont)
