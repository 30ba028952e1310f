# The CUDA backend (the only .cu files of the project). Built when nvcc is found (root
# CMakeLists.txt enables CUDA with CMAKE_CUDA_ARCHITECTURES 90); the CUDA runtime is linked
# statically, so the solver needs only the driver on the GPU machine.
find_package(CUDAToolkit REQUIRED)

add_library(scree_cuda_backend STATIC cuda_backend.cu cuda_memory.cu)
target_link_libraries(scree_cuda_backend PUBLIC scree_cpu_backend scree_physics CUDA::cudart_static)
set_target_properties(scree_cuda_backend PROPERTIES CUDA_SEPARABLE_COMPILATION OFF
                                                    POSITION_INDEPENDENT_CODE ON)
target_compile_options(scree_cuda_backend PRIVATE
  $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -lineinfo -Xptxas=-warn-spills>)

# SCREE_CUDA_FMAD=OFF: no fused multiply-add contraction (--fmad=false), as the CPU backend
# builds with -ffp-contract=off; GPU and CPU arithmetic then round alike.
option(SCREE_CUDA_FMAD "Let nvcc contract multiply-adds in the CUDA backend" ON)
if(NOT SCREE_CUDA_FMAD)
  target_compile_options(scree_cuda_backend PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--fmad=false>)
endif()

# SCREE_CUDA_FAST_DIVISION=ON (default): float division and square root as the hardware's
# approximations (div.full.f32, 2 ulp; sqrt.approx.f32) with float denormals flushed to zero,
# instead of IEEE-rounded ones (div.rn / sqrt.rn, 8-10 instructions each with their range check).
# The interaction passes are issue-bound on the pair terms (docs/benchmarks.md, the Nsight Compute
# profile): the approximations cut their instructions by 21 % and their registers from 72 to 64,
# 26 % / 36 % more particle-steps per second at 4.2 M / 13 M particles on an H200. Double arithmetic
# (positions) is unaffected. OFF together with SCREE_CUDA_FMAD=OFF: GPU and CPU round alike.
option(SCREE_CUDA_FAST_DIVISION "Approximate float division and sqrt, denormals flushed, in the CUDA backend" ON)
if(SCREE_CUDA_FAST_DIVISION)
  target_compile_options(scree_cuda_backend PRIVATE
    $<$<COMPILE_LANGUAGE:CUDA>:-prec-div=false -prec-sqrt=false -ftz=true>)
endif()
