#include "aclight/result.hpp"

namespace aclight {

const char* error_code_name(ErrorCode code) {
  switch (code) {
    case ErrorCode::kIo: return "io";
    case ErrorCode::kTruncated: return "truncated";
    case ErrorCode::kBadMagic: return "bad_magic";
    case ErrorCode::kBadBlockSize: return "bad_block_size";
    case ErrorCode::kBadFileSize: return "bad_file_size";
    case ErrorCode::kOffsetOutOfRange: return "offset_out_of_range";
    case ErrorCode::kFreeBlockInChain: return "free_block_in_chain";
    case ErrorCode::kChainCycle: return "chain_cycle";
    case ErrorCode::kChainTooShort: return "chain_too_short";
    case ErrorCode::kBadZlib: return "bad_zlib";
    case ErrorCode::kBadInflatedSize: return "bad_inflated_size";
    case ErrorCode::kTreeTooDeep: return "tree_too_deep";
    case ErrorCode::kTreeLoop: return "tree_loop";
    case ErrorCode::kNotFound: return "not_found";
    case ErrorCode::kBadVersion: return "bad_version";
    case ErrorCode::kBadCount: return "bad_count";
    case ErrorCode::kBadIndex: return "bad_index";
    case ErrorCode::kBadValue: return "bad_value";
    case ErrorCode::kParse: return "parse";
    case ErrorCode::kUnsupported: return "unsupported";
    case ErrorCode::kGl: return "gl";
  }
  return "unknown";
}

}  // namespace aclight
