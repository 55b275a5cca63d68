# The benchmark's inputs (bench/): what it reads from the LIGGGHTS peer files.
wetgran_add_test(test_peer_input SOURCES test_peerInput.cpp LIBS wetgran_bench)
