target_sources(aclight PRIVATE dat_file.cpp block_chain.cpp btree.cpp inflate_record.cpp
                               dat_writer.cpp)
