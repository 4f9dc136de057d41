"""The RoboCup Small Size League's wire protocols: SSL-Vision, the game controller's referee
message, grSim and the common simulation protocol (see ``bdi.ssl.proto``)."""
