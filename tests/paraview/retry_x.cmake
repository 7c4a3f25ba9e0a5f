# cmake -DCOMMAND=PROGRAM;ARG;... -P retry_x.cmake: runs the command, and again
# (three times at most) when it ended because ParaView could not connect to
# its X server. Debian's ParaView 5.11 now and then fails XOpenDisplay on an
# Xvfb that other clients reach (xdpyinfo: 30 of 30; pvbatch alone: about 1
# start in 10 on this machine, more under load): that is not what the tests
# test. Any other failure ends it at once, with the command's own output.
foreach(attempt 1 2 3)
  execute_process(COMMAND ${COMMAND} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(NOTICE "${out}${err}")
  if(status EQUAL 0)
    return()
  endif()
  if(NOT err MATCHES "bad X server connection")
    break()
  endif()
  message(NOTICE "retry_x: ParaView could not connect to its X server (attempt ${attempt} of 3)")
endforeach()
message(FATAL_ERROR "retry_x: ${COMMAND} failed: ${status}")
