benthic_test(geometry ply DEPS benthic::geometry GTest::gmock)
benthic_test(geometry point_cloud DEPS benthic::geometry GTest::gmock)
benthic_test(geometry triangle_mesh DEPS benthic::geometry GTest::gmock)
benthic_test(geometry ray_caster DEPS benthic::geometry)
