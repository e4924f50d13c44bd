
add_subdirectory(ipopt_peer)
