benthic_module(mesh
  SOURCES mesh_tool.cc clean.cc components.cc decimate.cc mesh_arrays.cc mesh_input.cc mesh_options.cc
          non_manifold.cc openmesh_mesh.cc poisson.cc run_mesh.cc sample_index.cc
          sample_scale.cc surface_samples.cc thin_faces.cc trim.cc vertex_attributes.cc
          fssr_method.cc corner_signs.cc fssr.cc fssr_evaluate.cc fssr_function.cc fssr_samples.cc
          leaf_loops.cc linear_octree.cc octree_isosurface.cc polygon_triangulation.cc
  PUBLIC_DEPS benthic::core benthic::geometry Eigen3::Eigen
  PRIVATE_DEPS OpenMeshCore OpenMeshTools TBB::tbb)
# Open3D is heavy: only poisson.cc and sample_index.cc see its headers.
target_link_libraries(benthic_mesh PRIVATE Open3D::Open3D)
# A false warning inside OpenMesh's property code (as in src/synth).
set_source_files_properties(decimate.cc openmesh_mesh.cc thin_faces.cc PROPERTIES
                            COMPILE_OPTIONS -Wno-maybe-uninitialized)
