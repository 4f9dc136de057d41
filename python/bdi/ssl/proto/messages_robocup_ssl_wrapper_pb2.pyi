from bdi.ssl.proto import messages_robocup_ssl_detection_pb2 as _messages_robocup_ssl_detection_pb2
from bdi.ssl.proto import messages_robocup_ssl_geometry_pb2 as _messages_robocup_ssl_geometry_pb2
from google.protobuf.internal import enum_type_wrapper as _enum_type_wrapper
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class SSL_Source(int, metaclass=_enum_type_wrapper.EnumTypeWrapper):
    __slots__ = ()
    SSL_SOURCE_UNKNOWN: _ClassVar[SSL_Source]
    SSL_SOURCE_OTHER: _ClassVar[SSL_Source]
    SSL_SOURCE_SSL_VISION: _ClassVar[SSL_Source]
    SSL_SOURCE_VISION_PROCESSOR: _ClassVar[SSL_Source]
    SSL_SOURCE_GRSIM: _ClassVar[SSL_Source]
    SSL_SOURCE_ERFORCE_SIM: _ClassVar[SSL_Source]
SSL_SOURCE_UNKNOWN: SSL_Source
SSL_SOURCE_OTHER: SSL_Source
SSL_SOURCE_SSL_VISION: SSL_Source
SSL_SOURCE_VISION_PROCESSOR: SSL_Source
SSL_SOURCE_GRSIM: SSL_Source
SSL_SOURCE_ERFORCE_SIM: SSL_Source

class SSL_WrapperPacket(_message.Message):
    __slots__ = ("detection", "geometry", "source")
    DETECTION_FIELD_NUMBER: _ClassVar[int]
    GEOMETRY_FIELD_NUMBER: _ClassVar[int]
    SOURCE_FIELD_NUMBER: _ClassVar[int]
    detection: _messages_robocup_ssl_detection_pb2.SSL_DetectionFrame
    geometry: _messages_robocup_ssl_geometry_pb2.SSL_GeometryData
    source: SSL_Source
    def __init__(self, detection: _Optional[_Union[_messages_robocup_ssl_detection_pb2.SSL_DetectionFrame, _Mapping]] = ..., geometry: _Optional[_Union[_messages_robocup_ssl_geometry_pb2.SSL_GeometryData, _Mapping]] = ..., source: _Optional[_Union[SSL_Source, str]] = ...) -> None: ...
