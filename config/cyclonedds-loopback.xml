<!-- SPDX-License-Identifier: Apache-2.0
     EDL-HIL default Cyclone DDS configuration: loopback only, so a run needs no network set-up
     and no sample leaves the host. Compiled into the bus library (bus/bus_dds.c); replace it by
     pointing CYCLONEDDS_URI at your own file (e.g. for a HIL set-up across two machines). The
     loopback interface has no multicast flag, so discovery is unicast to the local ports of
     participant indices 0..MaxAutoParticipantIndex. The endpoints wait for acknowledgements
     themselves before closing (bus_dds.c), so writers need not linger after deletion: a dead
     peer then costs one bounded wait, not one second per writer. -->
<CycloneDDS>
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <WriterLingerDuration>0 s</WriterLingerDuration>
    </Internal>
  </Domain>
</CycloneDDS>
