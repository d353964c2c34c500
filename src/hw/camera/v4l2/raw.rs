//! The few V4L2 structures and requests of the Linux UAPI header `linux/videodev2.h` that a
//! YUYV capture needs, laid out as the kernel does (`repr(C)` with the platform's `timeval` and
//! pointer-sized members, so 32-bit ARM robots and 64-bit hosts both match). The requests are
//! generated with nix's ioctl macros; the sizes are checked at compile time for 64-bit Linux
//! against the header (`sizeof` of each structure).

use libc::{c_ulong, c_void, timeval};

pub const BUF_TYPE_VIDEO_CAPTURE: u32 = 1;
pub const MEMORY_MMAP: u32 = 1;
pub const FIELD_NONE: u32 = 1;
pub const CAP_VIDEO_CAPTURE: u32 = 0x0000_0001;
pub const CAP_STREAMING: u32 = 0x0400_0000;
pub const CAP_DEVICE_CAPS: u32 = 0x8000_0000;
pub const CAPTURE_TIMEPERFRAME: u32 = 0x1000;
pub const BUF_FLAG_ERROR: u32 = 0x0040;

/// `V4L2_PIX_FMT_YUYV`.
pub const PIX_FMT_YUYV: u32 = u32::from_le_bytes(*b"YUYV");

pub const CID_EXPOSURE_AUTO: u32 = 0x009a_0901;
/// `V4L2_EXPOSURE_MANUAL` and `V4L2_EXPOSURE_APERTURE_PRIORITY` (the usual automatic mode).
pub const EXPOSURE_MANUAL: i32 = 1;
pub const EXPOSURE_APERTURE_PRIORITY: i32 = 3;
/// In units of 100 µs.
pub const CID_EXPOSURE_ABSOLUTE: u32 = 0x009a_0902;
pub const CID_AUTO_WHITE_BALANCE: u32 = 0x0098_090c;
pub const CID_WHITE_BALANCE_TEMPERATURE: u32 = 0x0098_091a;

#[repr(C)]
#[derive(Clone, Copy)]
pub struct Capability {
    pub driver: [u8; 16],
    pub card: [u8; 32],
    pub bus_info: [u8; 32],
    pub version: u32,
    pub capabilities: u32,
    pub device_caps: u32,
    pub reserved: [u32; 3],
}

#[repr(C)]
#[derive(Clone, Copy)]
pub struct PixFormat {
    pub width: u32,
    pub height: u32,
    pub pixelformat: u32,
    pub field: u32,
    pub bytesperline: u32,
    pub sizeimage: u32,
    pub colorspace: u32,
    pub private: u32,
    pub flags: u32,
    pub ycbcr_enc: u32,
    pub quantization: u32,
    pub xfer_func: u32,
}

/// `v4l2_format.fmt`: 200 bytes, pointer-aligned (one member holds pointers).
#[repr(C)]
#[derive(Clone, Copy)]
pub union FormatUnion {
    pub pix: PixFormat,
    pub raw: [u8; 200],
    pub align: *mut c_void,
}

#[repr(C)]
#[derive(Clone, Copy)]
pub struct Format {
    pub kind: u32,
    pub fmt: FormatUnion,
}

#[repr(C)]
#[derive(Clone, Copy)]
pub struct RequestBuffers {
    pub count: u32,
    pub kind: u32,
    pub memory: u32,
    pub capabilities: u32,
    pub flags: u32,
}

#[repr(C)]
#[derive(Clone, Copy)]
pub struct Timecode {
    pub kind: u32,
    pub flags: u32,
    pub frames: u8,
    pub seconds: u8,
    pub minutes: u8,
    pub hours: u8,
    pub userbits: [u8; 4],
}

#[repr(C)]
#[derive(Clone, Copy)]
pub union BufferLocation {
    pub offset: u32,
    pub userptr: c_ulong,
    pub planes: *mut c_void,
    pub fd: i32,
}

#[repr(C)]
#[derive(Clone, Copy)]
pub struct Buffer {
    pub index: u32,
    pub kind: u32,
    pub bytesused: u32,
    pub flags: u32,
    pub field: u32,
    pub timestamp: timeval,
    pub timecode: Timecode,
    pub sequence: u32,
    pub memory: u32,
    pub m: BufferLocation,
    pub length: u32,
    pub reserved2: u32,
    pub request_fd: i32,
}

#[repr(C)]
#[derive(Clone, Copy)]
pub struct Fraction {
    pub numerator: u32,
    pub denominator: u32,
}

#[repr(C)]
#[derive(Clone, Copy)]
pub struct CaptureParm {
    pub capability: u32,
    pub capturemode: u32,
    pub timeperframe: Fraction,
    pub extendedmode: u32,
    pub readbuffers: u32,
    pub reserved: [u32; 4],
}

#[repr(C)]
#[derive(Clone, Copy)]
pub union StreamParmUnion {
    pub capture: CaptureParm,
    pub raw: [u8; 200],
}

#[repr(C)]
#[derive(Clone, Copy)]
pub struct StreamParm {
    pub kind: u32,
    pub parm: StreamParmUnion,
}

#[repr(C)]
#[derive(Clone, Copy)]
pub struct Control {
    pub id: u32,
    pub value: i32,
}

// The sizes `linux/videodev2.h` gives on 64-bit Linux; a wrong layout would also change the
// request numbers the macros encode.
#[cfg(target_pointer_width = "64")]
const _: () = {
    assert!(std::mem::size_of::<Capability>() == 104);
    assert!(std::mem::size_of::<Format>() == 208);
    assert!(std::mem::size_of::<RequestBuffers>() == 20);
    assert!(std::mem::size_of::<Buffer>() == 88);
    assert!(std::mem::offset_of!(Buffer, m) == 64);
    assert!(std::mem::size_of::<StreamParm>() == 204);
    assert!(std::mem::size_of::<Control>() == 8);
};

nix::ioctl_read!(query_capability, b'V', 0, Capability);
nix::ioctl_readwrite!(set_format, b'V', 5, Format);
nix::ioctl_readwrite!(request_buffers, b'V', 8, RequestBuffers);
nix::ioctl_readwrite!(query_buffer, b'V', 9, Buffer);
nix::ioctl_readwrite!(queue_buffer, b'V', 15, Buffer);
nix::ioctl_readwrite!(dequeue_buffer, b'V', 17, Buffer);
nix::ioctl_write_ptr!(stream_on, b'V', 18, libc::c_int);
nix::ioctl_write_ptr!(stream_off, b'V', 19, libc::c_int);
nix::ioctl_readwrite!(set_stream_parameters, b'V', 22, StreamParm);
nix::ioctl_readwrite!(set_control, b'V', 28, Control);
