<?xml version="1.0" encoding="UTF-8"?>
<!-- A stage-2 genome: the LRF reading bends the horizontal wave (protected division keeps a
     zero reading harmless), the vertical tree scales the horizontal one. -->
<genome version="1" fitness="1.25" label="sensing example">
  <lrf orientation="96" range="128" threshold="100"/>
  <horizontal>
    <add>
      <mul><const value="0.4"/><sin><sub><time/><segment_id/></sub></sin></mul>
      <div><lrf/><mul><const value="400"/><pi/></mul></div>
    </add>
  </horizontal>
  <vertical>
    <mul><div><adf/><const value="2"/></div><cos><time/></cos></mul>
  </vertical>
</genome>
