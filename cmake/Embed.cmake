# aclight_embed(TARGET SYMBOL FILE): compiles FILE into TARGET as
#   extern "C++" namespace aclight::embedded { extern const unsigned char SYMBOL[]; extern const size_t SYMBOL_size; }
# The bytes are generated at build time from the file on disk, so editing data/ or shaders/
# rebuilds what embeds it. Access through the declaration in src/common/embedded.hpp.
function(aclight_embed target symbol file)
  get_filename_component(abs ${file} ABSOLUTE)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_${symbol}.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${abs} -DOUTPUT=${out} -DSYMBOL=${symbol}
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFile.cmake
    DEPENDS ${abs} ${PROJECT_SOURCE_DIR}/cmake/EmbedFile.cmake
    COMMENT "Embedding ${file} as ${symbol}")
  target_sources(${target} PRIVATE ${out})
endfunction()
