target_sources(manikin_obj PRIVATE geometry.cpp encode.cpp systems.cpp iic_topology.cpp frame_solve.cpp
                                   vertex_solve.cpp decode.cpp blend.cpp)
