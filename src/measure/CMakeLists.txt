target_sources(manikin_obj PRIVATE landmarks.cpp hull.cpp gradient.cpp slice.cpp surface_path.cpp volume.cpp tape.cpp
               items_table.cpp protocol_items.cpp definition_text.cpp)
