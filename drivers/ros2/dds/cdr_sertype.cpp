#include "drivers/ros2/dds/cdr_sertype.h"

#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>
#include <dds/ddsi/q_radmin.h>

#include <cstdio>
#include <cstring>
#include <new>

namespace camstick::ros2::dds {
namespace {

using Bytes = std::vector<std::uint8_t>;

/// One sample in Cyclone's hands: the generic header, then the CDR bytes.
struct CdrSerdata : ddsi_serdata {
  Bytes bytes;
};

CdrSerdata* new_serdata(const ddsi_sertype* type, ddsi_serdata_kind kind) {
  auto* d = new (std::nothrow) CdrSerdata();
  if (d != nullptr) ddsi_serdata_init(d, type, kind);
  return d;
}

const CdrSerdata* as_cdr(const ddsi_serdata* d) { return static_cast<const CdrSerdata*>(d); }

// ---- serdata operations ----

bool eqkey(const ddsi_serdata*, const ddsi_serdata*) { return true; }  // keyless: one instance

uint32_t get_size(const ddsi_serdata* d) { return static_cast<uint32_t>(as_cdr(d)->bytes.size()); }

ddsi_serdata* from_ser(const ddsi_sertype* type, ddsi_serdata_kind kind, const nn_rdata* fragchain, size_t size) {
  CdrSerdata* d = new_serdata(type, kind);
  if (d == nullptr) return nullptr;
  d->bytes.resize(size);
  // The fragments may overlap; each copies only what lies beyond the bytes copied so far.
  uint32_t copied = 0;
  for (; fragchain != nullptr; fragchain = fragchain->nextfrag) {
    if (fragchain->maxp1 <= copied) continue;
    const unsigned char* payload = NN_RMSG_PAYLOADOFF(fragchain->rmsg, NN_RDATA_PAYLOAD_OFF(fragchain));
    const uint32_t end = std::min<uint32_t>(fragchain->maxp1, static_cast<uint32_t>(size));
    if (end > copied) std::memcpy(d->bytes.data() + copied, payload + (copied - fragchain->min), end - copied);
    copied = std::max(copied, end);
  }
  return d;
}

ddsi_serdata* from_ser_iov(const ddsi_sertype* type, ddsi_serdata_kind kind, ddsrt_msg_iovlen_t niov,
                           const ddsrt_iovec_t* iov, size_t size) {
  CdrSerdata* d = new_serdata(type, kind);
  if (d == nullptr) return nullptr;
  d->bytes.reserve(size);
  for (ddsrt_msg_iovlen_t i = 0; i < niov; ++i) {
    const auto* base = static_cast<const std::uint8_t*>(iov[i].iov_base);
    d->bytes.insert(d->bytes.end(), base, base + iov[i].iov_len);
  }
  return d;
}

ddsi_serdata* from_keyhash(const ddsi_sertype* type, const ddsi_keyhash*) { return new_serdata(type, SDK_KEY); }

ddsi_serdata* from_sample(const ddsi_sertype* type, ddsi_serdata_kind kind, const void* sample) {
  CdrSerdata* d = new_serdata(type, kind);
  if (d != nullptr && kind == SDK_DATA) d->bytes = *static_cast<const Bytes*>(sample);
  return d;
}

void to_ser(const ddsi_serdata* d, size_t off, size_t sz, void* buf) {
  std::memcpy(buf, as_cdr(d)->bytes.data() + off, sz);
}

ddsi_serdata* to_ser_ref(const ddsi_serdata* d, size_t off, size_t sz, ddsrt_iovec_t* ref) {
  ref->iov_base = const_cast<std::uint8_t*>(as_cdr(d)->bytes.data() + off);
  ref->iov_len = static_cast<ddsrt_iov_len_t>(sz);
  return ddsi_serdata_ref(d);
}

void to_ser_unref(ddsi_serdata* d, const ddsrt_iovec_t*) { ddsi_serdata_unref(d); }

bool to_sample(const ddsi_serdata* d, void* sample, void**, void*) {
  if (d->kind == SDK_DATA) *static_cast<Bytes*>(sample) = as_cdr(d)->bytes;
  return true;
}

ddsi_serdata* to_untyped(const ddsi_serdata* d) {
  CdrSerdata* untyped = new_serdata(d->type, SDK_KEY);
  if (untyped != nullptr) untyped->type = nullptr;
  return untyped;
}

bool untyped_to_sample(const ddsi_sertype*, const ddsi_serdata*, void*, void**, void*) { return true; }

void free_serdata(ddsi_serdata* d) { delete static_cast<CdrSerdata*>(d); }

size_t print(const ddsi_sertype*, const ddsi_serdata* d, char* buf, size_t size) {
  return static_cast<size_t>(std::snprintf(buf, size, "(%zu CDR bytes)", d ? as_cdr(d)->bytes.size() : 0));
}

void get_keyhash(const ddsi_serdata*, ddsi_keyhash* buf, bool) { std::memset(buf, 0, sizeof *buf); }

const ddsi_serdata_ops kSerdataOps = {
    eqkey,        get_size,  from_ser,   from_ser_iov,      from_keyhash, from_sample, to_ser,     to_ser_ref,
    to_ser_unref, to_sample, to_untyped, untyped_to_sample, free_serdata, print,       get_keyhash};

// ---- sertype operations: samples are Bytes ----

void free_sertype(ddsi_sertype* type) {
  ddsi_sertype_fini(type);
  delete type;
}

void zero_samples(const ddsi_sertype*, void* samples, size_t count) {
  for (size_t i = 0; i < count; ++i) static_cast<Bytes*>(samples)[i].clear();
}

void realloc_samples(void** ptrs, const ddsi_sertype*, void* old, size_t oldcount, size_t count) {
  auto* fresh = new Bytes[count];
  auto* previous = static_cast<Bytes*>(old);
  for (size_t i = 0; i < std::min(oldcount, count); ++i) fresh[i] = std::move(previous[i]);
  delete[] previous;
  for (size_t i = 0; i < count; ++i) ptrs[i] = &fresh[i];
}

void free_samples(const ddsi_sertype*, void** ptrs, size_t count, dds_free_op_t op) {
  if (count == 0) return;
  if (op & DDS_FREE_CONTENTS_BIT) {
    for (size_t i = 0; i < count; ++i) static_cast<Bytes*>(ptrs[i])->clear();
  }
  if (op & DDS_FREE_ALL_BIT) delete[] static_cast<Bytes*>(ptrs[0]);
}

bool equal(const ddsi_sertype*, const ddsi_sertype*) { return true; }  // same name and ops: same type
uint32_t hash(const ddsi_sertype*) { return 0x43445231u; }

size_t serialized_size(const ddsi_sertype*, const void* sample) { return static_cast<const Bytes*>(sample)->size(); }

bool serialize_into(const ddsi_sertype*, const void* sample, void* buffer, size_t size) {
  const Bytes& bytes = *static_cast<const Bytes*>(sample);
  if (size < bytes.size()) return false;
  std::memcpy(buffer, bytes.data(), bytes.size());
  return true;
}

const ddsi_sertype_ops kSertypeOps = {
    ddsi_sertype_v0, nullptr, free_sertype, zero_samples, realloc_samples, free_samples,  equal, hash,
    nullptr,         nullptr, nullptr,      nullptr,      serialized_size, serialize_into};

}  // namespace

ddsi_sertype* make_cdr_sertype(const std::string& dds_type_name) {
  auto* type = new ddsi_sertype();
  ddsi_sertype_init(type, dds_type_name.c_str(), &kSertypeOps, &kSerdataOps, true);
  return type;
}

ddsi_serdata* make_cdr_serdata(const ddsi_sertype* type, std::span<const std::uint8_t> cdr) {
  CdrSerdata* d = new_serdata(type, SDK_DATA);
  if (d != nullptr) d->bytes.assign(cdr.begin(), cdr.end());
  return d;
}

std::vector<std::uint8_t> serdata_bytes(const ddsi_serdata* serdata) {
  Bytes bytes(ddsi_serdata_size(serdata));
  ddsi_serdata_to_ser(serdata, 0, bytes.size(), bytes.data());
  return bytes;
}

}  // namespace camstick::ros2::dds
