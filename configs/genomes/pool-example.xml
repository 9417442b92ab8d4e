<?xml version="1.0" encoding="UTF-8"?>
<!-- A <genomes> document (a pool or population): genomes in file order, each optionally with
     its fitness; an inner <genome> inherits the version of <genomes> if it has none. -->
<genomes version="1">
  <genome fitness="2.5">
    <lrf orientation="128" range="64" threshold="0"/>
    <horizontal><mul><const value="0.45"/><sin><add><segment_id/><time/></add></sin></mul></horizontal>
    <vertical><mul><const value="0.5"/><adf/></mul></vertical>
  </genome>
  <genome version="1" fitness="1.75" label="constant bend">
    <lrf orientation="0" range="255" threshold="255"/>
    <horizontal><div><pi/><const value="8"/></div></horizontal>
    <vertical><const value="0.1"/></vertical>
  </genome>
</genomes>
