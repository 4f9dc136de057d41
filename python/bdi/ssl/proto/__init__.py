"""Protocol buffer definitions of the SSL wire protocols, and the Python code generated from them.

The ``.proto`` files here are this project's own copies of the published definitions (each one
names its source at its top); the ``*_pb2.py`` / ``*_pb2.pyi`` modules are generated from them by
``python -m bdi.ssl.proto.generate`` and committed. README.md beside this file has the details.

The published definitions declare no protobuf ``package``: every message is in the root namespace
(``SSL_WrapperPacket``, ``Referee``, ``grSim_Packet``, ``RobotControl``, ...), exactly as the
other implementations name them. One process can therefore hold only one set of them in protobuf's
default descriptor pool: do not import another copy of the SSL definitions alongside these.
"""
