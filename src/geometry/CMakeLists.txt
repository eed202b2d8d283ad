benthic_module(geometry
  SOURCES obj.cc ply_data.cc ply_read.cc ply_write.cc point_cloud.cc ray_caster.cc
          triangle_mesh.cc vertex_columns.cc
  PUBLIC_DEPS benthic::core Eigen3::Eigen
  PRIVATE_DEPS embree)
