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
