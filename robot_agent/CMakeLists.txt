# robot_agent/: the agent's side of vbrl, one room per part, each a library:
#   link/       vbrl_agent_link  the protocol seen from a robot: attach to a server, report, resend,
#                                repeat an action until the state changes (body.h: any robot),
#                                count how episodes ended
#   sim/        vbrl_sim         the simulated robot (world, camera projection and drawn frames) and
#                                sim_agent, K of them in one process
#   real/       vbrl_real        a real robot's camera and motors, its loop with the server
#                                (real_loop.h), and real_agent
#   referee/    vbrl_referee     the calls that end a real robot's episodes, and the referee program
#   calibrate/  vbrl_calibration the blob detector's colours for a camera, and vbrl_calibrate
#   emulator/   vbrl_emulator    the simulated field dressed up as a camera robot (robot_emulator)
# vbrl_robot is all of them but the emulator, for the trainer, the benchmarks and the tests.
add_subdirectory(link)
add_subdirectory(sim)
add_subdirectory(referee)
add_subdirectory(real)
add_subdirectory(calibrate)
add_subdirectory(emulator)
add_library(vbrl_robot INTERFACE)
target_link_libraries(vbrl_robot INTERFACE vbrl_agent_link vbrl_sim vbrl_referee vbrl_real vbrl_calibration)
