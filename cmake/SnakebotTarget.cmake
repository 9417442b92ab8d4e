# Compile options shared by every target of ours. Dependency headers come in through imported
# targets, whose include directories CMake marks SYSTEM, so their warnings stay silent.
function(snakebot_target_options target)
  # -ffp-contract=off: fused multiply-add changes ODE trajectories; results must not depend on it.
  target_compile_options(${target} PRIVATE -ffp-contract=off
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual
    -Wimplicit-fallthrough)
  if(SNAKEBOT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(SNAKEBOT_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -g
      -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
