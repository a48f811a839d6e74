# The independent certificate checker (issue 5). Until it lands this folder holds
# only a placeholder library, so that the layout and the dependency rule exist:
# certify/ links the kernel's public headers only.
add_library(grasp_certify STATIC placeholder.cpp)
target_link_libraries(grasp_certify PUBLIC grasp_kernel)
