# Script mode, the ctest of `aclight shaders` (docs/gpu.md "Exporting the shaders"): runs
#   CLI shaders --model MODEL --layout LAYOUT [FLAGS] -o OUT_DIR
# and checks what it wrote against docs/gpu.md, independently of the code that wrote it:
# - every program's two stages are there, each compiles with VALIDATOR (glslangValidator) as
#   written, starts with `#version 410 core`, has no `#include` left, and carries exactly the
#   defines DEFINES (and none of the other two);
# - with --spirv, each NAME.spv passes SPIRV_VAL (spirv-val) when given;
# - with --hlsl and COMPILE_HLSL, each NAME.hlsl compiles as HLSL (glslangValidator -D, main);
# - with --hlsl / --msl, each NAME.hlsl / NAME.metal has its entry point, its stage's system
#   values, `precise` arithmetic (not in the NON-RETAIL gradient sky.frag), and the uniform blocks with their std140 offsets (ubo.hpp:
#   cell_ambient 0, lights 16, ndotl_floor 272, ceiling 276, light_count 280, layout 284,
#   fog_color 288, fog_params 304, i.e. HLSL registers c0, c1, c17.x–w, c18, c19).
cmake_policy(VERSION 3.25)
set(programs terrain mesh mesh_instanced sky interior object)
# The stages that include lighting.glsl (SceneLighting) and d3d_lighting.glsl (HardwareLighting).
set(scene_stages terrain.vert terrain.frag mesh.vert mesh.frag mesh_instanced.vert
    mesh_instanced.frag sky.frag object.vert object.frag)
set(hardware_stages interior.vert object.vert)
set(all_defines ACLIGHT_TRUNCATE_BYTES ACLIGHT_PER_PIXEL ACLIGHT_UBO_LAYOUT_A)

file(REMOVE_RECURSE ${OUT_DIR})
execute_process(COMMAND ${CLI} shaders --model ${MODEL} --layout ${LAYOUT} ${FLAGS} -o ${OUT_DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "aclight shaders --model ${MODEL} --layout ${LAYOUT} ${FLAGS}: exit ${rc}\n${err}")
endif()

function(expect_in text needle what)
  string(FIND "${text}" "${needle}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what}: '${needle}' not found")
  endif()
endfunction()

set(count 0)
foreach(program IN LISTS programs)
  foreach(stage vert frag)
    set(name ${program}.${stage})
    set(path ${OUT_DIR}/${name})
    if(NOT EXISTS ${path})
      message(FATAL_ERROR "${name} was not written")
    endif()
    math(EXPR count "${count} + 1")
    expect_in("${out}" "${path}\n" "stdout (the files written)")
    file(READ ${path} glsl)
    string(FIND "${glsl}" "#version 410 core\n" at)
    if(NOT at EQUAL 0)
      message(FATAL_ERROR "${name}: the first line is not #version 410 core")
    endif()
    if("\n${glsl}" MATCHES "\n[ \t]*#[ \t]*include")
      message(FATAL_ERROR "${name}: an #include line is left")
    endif()
    foreach(define IN LISTS all_defines)
      string(FIND "${glsl}" "#define ${define} 1\n" at)
      if(define IN_LIST DEFINES AND at EQUAL -1)
        message(FATAL_ERROR "${name}: ${define} is not defined (model ${MODEL}, layout ${LAYOUT})")
      elseif(NOT define IN_LIST DEFINES AND NOT at EQUAL -1)
        message(FATAL_ERROR "${name}: ${define} is defined (model ${MODEL}, layout ${LAYOUT})")
      endif()
    endforeach()
    list(APPEND glsl_files ${path})

    if("--spirv" IN_LIST FLAGS)
      if(NOT EXISTS ${path}.spv)
        message(FATAL_ERROR "${name}.spv was not written")
      endif()
      if(SPIRV_VAL)
        execute_process(COMMAND ${SPIRV_VAL} ${path}.spv RESULT_VARIABLE rc OUTPUT_VARIABLE log
                        ERROR_VARIABLE log)
        if(NOT rc EQUAL 0)
          message(FATAL_ERROR "spirv-val rejects ${name}.spv:\n${log}")
        endif()
      endif()
    endif()

    if("--hlsl" IN_LIST FLAGS)
      file(READ ${path}.hlsl hlsl)
      expect_in("${hlsl}" "SPIRV_Cross_Output main(SPIRV_Cross_Input stage_input)" ${name}.hlsl)
      if(stage STREQUAL "vert")
        expect_in("${hlsl}" ": SV_Position;" ${name}.hlsl)
      else()
        expect_in("${hlsl}" ": SV_Target0;" ${name}.hlsl)
      endif()
      if(name IN_LIST scene_stages)
        expect_in("${hlsl}" "cbuffer SceneLighting" ${name}.hlsl)
        expect_in("${hlsl}" "_cell_ambient : packoffset(c0);" ${name}.hlsl)
        expect_in("${hlsl}" "_lights[8] : packoffset(c1);" ${name}.hlsl)
        expect_in("${hlsl}" "_ndotl_floor : packoffset(c17);" ${name}.hlsl)
        expect_in("${hlsl}" "_ceiling : packoffset(c17.y);" ${name}.hlsl)
        expect_in("${hlsl}" "_light_count : packoffset(c17.z);" ${name}.hlsl)
        expect_in("${hlsl}" "_ubo_layout : packoffset(c17.w);" ${name}.hlsl)
        expect_in("${hlsl}" "_fog_color : packoffset(c18);" ${name}.hlsl)
        expect_in("${hlsl}" "_fog_params : packoffset(c19);" ${name}.hlsl)
      endif()
      if(name IN_LIST hardware_stages)
        expect_in("${hlsl}" "cbuffer HardwareLighting" ${name}.hlsl)
        expect_in("${hlsl}" "_d3d_ambient : packoffset(c0);" ${name}.hlsl)
        expect_in("${hlsl}" "_d3d_lights[8] : packoffset(c1);" ${name}.hlsl)
      endif()
      if((name IN_LIST scene_stages AND NOT name STREQUAL "sky.frag") OR
         name IN_LIST hardware_stages)
        expect_in("${hlsl}" "precise float" ${name}.hlsl)
      endif()
      # Compiled as HLSL by glslang's HLSL front end (no fxc or dxc in Debian 12), entry main:
      # ~60 ms of CPU a file, so in one configuration only (COMPILE_HLSL).
      if(COMPILE_HLSL)
        execute_process(COMMAND ${VALIDATOR} -D -e main -S ${stage} -V -o ${path}.hlsl.spv
                                ${path}.hlsl
                        RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
        if(NOT rc EQUAL 0)
          message(FATAL_ERROR "glslangValidator -D (HLSL) rejects ${name}.hlsl:\n${log}")
        endif()
      endif()
    endif()

    if("--msl" IN_LIST FLAGS)
      file(READ ${path}.metal msl)
      if(stage STREQUAL "vert")
        expect_in("${msl}" "vertex ${program}_vert_out ${program}_vert(" ${name}.metal)
      else()
        expect_in("${msl}" "fragment ${program}_frag_out ${program}_frag(" ${name}.metal)
      endif()
      if(name IN_LIST scene_stages)
        expect_in("${msl}" "struct SceneLighting" ${name}.metal)
        foreach(member "float4 cell_ambient;" "AclLight lights[8];" "float ndotl_floor;"
                       "float ceiling;" "int light_count;" "int ubo_layout;" "float4 fog_color;"
                       "float4 fog_params;")
          expect_in("${msl}" "${member}" ${name}.metal)
        endforeach()
      endif()
      if(name IN_LIST hardware_stages)
        expect_in("${msl}" "struct HardwareLighting" ${name}.metal)
      endif()
    endif()
  endforeach()
endforeach()
# One glslangValidator run compiles every file on its own (no linking); it names each file.
execute_process(COMMAND ${VALIDATOR} ${glsl_files} RESULT_VARIABLE rc OUTPUT_VARIABLE log
                ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "glslangValidator rejects an exported stage:\n${log}")
endif()
if(NOT count EQUAL 12)
  message(FATAL_ERROR "${count} stages checked, 12 expected")
endif()
