<?xml version="1.0" encoding="UTF-8"?>
<!-- hopsweep's default DDS profile: everything stays on this machine (UDP on 127.0.0.1, unicast discovery, no multicast).
     No shared memory: in Fast DDS 2.9.1 a process killed (kill -9, abort) and started again under
     the same participant slot cleans up its predecessor's segment while the others keep writing
     into the deleted one, so a restarted worker never receives another assignment
     (tests/integration/poison_job_test.sh; eProsima/Fast-DDS#4728). Over loopback UDP the
     coordinator ingests as fast (docs/benchmarks.md, "Shared memory off").
     QoS per topic is the data_writer / data_reader
     profile named after the topic. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <!-- UDP on the loopback interface only: nothing leaves this machine. -->
        <transport_id>hopsweep_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <maxInitialPeersRange>64</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="hopsweep_participant" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>hopsweep_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <!-- A lost participant (killed worker) is noticed within ~2 s. -->
            <leaseDuration><sec>2</sec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
          <!-- Unicast discovery on 127.0.0.1 only: no multicast is sent or listened to. -->
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <data_writer profile_name="hopsweep_work_requests">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>2</sec></lease_duration><announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period></liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="hopsweep_work_requests">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>2</sec></lease_duration><announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period></liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <data_writer profile_name="hopsweep_assignments">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>2</sec></lease_duration><announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period></liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="hopsweep_assignments">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>2</sec></lease_duration><announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period></liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <data_writer profile_name="hopsweep_results">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>2</sec></lease_duration><announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period></liveliness>
      </qos>
      <!-- A worker's compute thread waits for the coordinator's acknowledgement of each batch (it
           writes again what is not acknowledged), and a reader acknowledges on the writer's
           heartbeat (a large batch carries one; a small one, as a job's last, waits for the period):
           at 3 s a small job cost 3 s, at 20 ms the paper run's jobs 4x their computing; shorter
           costs the coordinator CPU under full load (+4 % per sample at 2 ms, +8 % at 1 ms;
           docs/benchmarks.md, "Result heartbeats"). Heartbeats go out only while a batch is
           unacknowledged. -->
      <times><heartbeatPeriod><sec>0</sec><nanosec>2000000</nanosec></heartbeatPeriod></times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="hopsweep_results">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <!-- Acknowledged at the heartbeat, not Fast DDS's 5 ms later: a worker waits for it. -->
      <times><heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay></times>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>2</sec></lease_duration><announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period></liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <data_writer profile_name="hopsweep_control_requests">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>2</sec></lease_duration><announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period></liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="hopsweep_control_requests">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>2</sec></lease_duration><announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period></liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <data_writer profile_name="hopsweep_control_replies">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>2</sec></lease_duration><announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period></liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="hopsweep_control_replies">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>2</sec></lease_duration><announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period></liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <data_writer profile_name="hopsweep_progress">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>2</sec></lease_duration><announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period></liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="hopsweep_progress">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>2</sec></lease_duration><announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period></liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
  </profiles>
</dds>
