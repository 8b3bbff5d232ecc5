# A project outside the manikin tree that uses an installed manikin, as a CAD host would.
cmake_minimum_required(VERSION 3.25)
project(manikin_consumer C CXX)
find_package(manikin 0.1 REQUIRED)
add_executable(consumer_shared consumer.c)
target_link_libraries(consumer_shared PRIVATE manikin::manikin)
add_executable(consumer_static consumer.c)
target_link_libraries(consumer_static PRIVATE manikin::manikin_static)
set_target_properties(consumer_static PROPERTIES LINKER_LANGUAGE CXX)
