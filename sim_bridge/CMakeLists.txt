# Simulator bridge (issue 3): see docs/simulator.md
