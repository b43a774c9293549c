# tcp_square: a scripted, proprioception-only controller (controllers/scripted/
# tcp_square_controller.h) for rehearsing the hardware path: tts run --backend franka
# --robot-ip 127.0.0.1 --no-realtime --controller tcp_square (the FCI emulator), then a real arm.
# These are the defaults (a test keeps the two equal). Lengths in m, speeds in m/s, times in s.
# Unknown keys are refused.

side_m: 0.1      # the square's edge, along +x and +y of the base from where the TCP starts
speed_mps: 0.1   # TCP speed along the edges
dwell_s: 0.5     # pause at each corner
gripper: true    # close at corners 2 and 4, open at 1 and 3
