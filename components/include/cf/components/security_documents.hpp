#pragma once
// The DDS Security documents, written from the topic table (deploy/security/make-pki.sh signs them):
// the governance (every topic's data, metadata, discovery and liveliness encrypted; only authenticated,
// permitted participants join) and one host's permissions. The ground publishes the fleet topics; drone N
// publishes every vehicle-scope topic in its own partition only, reads its on-board topics there, and
// reads the other drones' link topics. Fast DDS 2.9 takes a topic's rule from the first allow rule that
// names it and pools the partitions of that rule's criteria, so each rule holds topics with the same
// partitions.
#include <string>

namespace cf::security {

// The subject a host's certificate carries, in the RFC 2253 order the permissions must use.
std::string subject_of(const std::string& host);
// The same, in the slash form openssl's -subj takes.
std::string openssl_subject_of(const std::string& host);

std::string governance_xml();
// `host`: "ground", or a drone id.
std::string permissions_xml(const std::string& host);

}  // namespace cf::security
