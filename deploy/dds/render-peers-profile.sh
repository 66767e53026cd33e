#!/usr/bin/env bash
# Renders the profile for hopsweep across hosts by unicast initial peers, with no discovery
# server: what a secured domain uses, because Fast DDS 2.9.1's discovery server has no
# DDS-Security (docs/deploy.md). One profile per host:
#   render-peers-profile.sh THIS_HOST_ADDRESS [OTHER_HOST_ADDRESS...] > profile.xml
# then run every hopsweep program of that host with --dds-profile profile.xml (or
# HOPSWEEP_DDS_PROFILE). Discovery is sent to the listed hosts (no multicast, sent or listened
# to), and answered by whoever hears it: a worker's or a client's host needs to list only the
# coordinator's host, and the coordinator's none but its own (tests/integration/netns_lib.sh
# renders exactly that). UDP is bound to this host's address and is the only transport: the services run
# as their own users, and Fast DDS 2.9.1's shared memory does not work between users (its
# segments are 0644: a coordinator never hears a CLI run by another user; checked here).
# Topic QoS is hopsweep-local.xml's, copied in.
set -euo pipefail
usage() { echo "usage: $0 THIS_HOST_ADDRESS [OTHER_HOST_ADDRESS...]" >&2; exit 2; }
[ $# -ge 1 ] || usage
ipv4='^([0-9]{1,3})\.([0-9]{1,3})\.([0-9]{1,3})\.([0-9]{1,3})$'
for a in "$@"; do
  [[ $a =~ $ipv4 ]] && [ "${BASH_REMATCH[1]}" -le 255 ] && [ "${BASH_REMATCH[2]}" -le 255 ] &&
    [ "${BASH_REMATCH[3]}" -le 255 ] && [ "${BASH_REMATCH[4]}" -le 255 ] ||
    { echo "$0: address '$a' is not an IPv4 address (a.b.c.d, each 0-255)" >&2; exit 2; }
done
self=$1
locators=""
for a in "$@"; do locators+="            <locator><udpv4><address>$a</address></udpv4></locator>"$'\n'; done
cat <<XML
<?xml version="1.0" encoding="UTF-8"?>
<!-- hopsweep across hosts by unicast initial peers (rendered by render-peers-profile.sh for
     host $self). No multicast; UDP on $self only, no shared memory (it fails between users).
     QoS per topic is the data_writer / data_reader profile named after the topic. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>hopsweep_udp_host</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>$self</address></interfaceWhiteList>
        <!-- Discovery reaches the first 16 participants of each host (a coordinator, workers,
             CLI commands) on each listed address. -->
        <maxInitialPeersRange>16</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="hopsweep_participant" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>hopsweep_udp_host</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>2</sec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>$self</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
$locators          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

XML
# Every topic's writer and reader QoS, as on one machine.
sed -n '/<data_writer profile_name="hopsweep_work_requests">/,/<\/profiles>/p' "$(dirname "$0")/hopsweep-local.xml"
echo "</dds>"
