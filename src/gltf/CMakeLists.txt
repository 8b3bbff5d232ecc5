# glTF 2.0 export (JSON via nlohmann/json, linked privately by src/skeleton).
target_sources(manikin_obj PRIVATE gltf_scene.cpp gltf_writer.cpp gltf_reader.cpp body_scene.cpp)
