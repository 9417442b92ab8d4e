<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="73.5463176372282" generation="5" index="114" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5728245894645571233">
    <genome version="2">
      <lrf orientation="200" range="129" threshold="128" />
      <horizontal>
        <mul>
          <mul>
            <add>
              <lrf />
              <cos>
                <pi />
              </cos>
            </add>
            <lrf />
          </mul>
          <sub>
            <sub>
              <segment_id />
              <const value="0.5107315490450741" />
            </sub>
            <cos>
              <segment_id />
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="65.68380557802875" generation="39" index="125" scene="corridor" terrain="rough" map_seed="8912715096987325882" trial_seeds="6492939164283564317">
    <genome version="2">
      <lrf orientation="187" range="62" threshold="128" />
      <horizontal>
        <mul>
          <cos>
            <add>
              <sin>
                <sub>
                  <pi />
                  <mul>
                    <sub>
                      <sin>
                        <div>
                          <time />
                          <segment_id />
                        </div>
                      </sin>
                      <lrf />
                    </sub>
                    <div>
                      <time />
                      <cos>
                        <sub>
                          <add>
                            <sub>
                              <const value="1.5168255663690775" />
                              <lrf />
                            </sub>
                            <time />
                          </add>
                          <sub>
                            <pi />
                            <pi />
                          </sub>
                        </sub>
                      </cos>
                    </div>
                  </mul>
                </sub>
              </sin>
              <sin>
                <sub>
                  <const value="1.5168255663690775" />
                  <lrf />
                </sub>
              </sin>
            </add>
          </cos>
          <div>
            <mul>
              <div>
                <segment_id />
                <pi />
              </div>
              <sin>
                <div>
                  <time />
                  <segment_id />
                </div>
              </sin>
            </mul>
            <cos>
              <div>
                <sub>
                  <add>
                    <lrf />
                    <pi />
                  </add>
                  <add>
                    <segment_id />
                    <sin>
                      <time />
                    </sin>
                  </add>
                </sub>
                <div>
                  <time />
                  <time />
                </div>
              </div>
            </cos>
          </div>
        </mul>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="61.367082515038334" generation="38" index="106" scene="corridor" terrain="rough" map_seed="3176486493437351362" trial_seeds="4472758397126086468">
    <genome version="2">
      <lrf orientation="187" range="62" threshold="128" />
      <horizontal>
        <mul>
          <cos>
            <add>
              <sin>
                <sub>
                  <pi />
                  <mul>
                    <sub>
                      <sin>
                        <div>
                          <time />
                          <segment_id />
                        </div>
                      </sin>
                      <lrf />
                    </sub>
                    <div>
                      <time />
                      <cos>
                        <div>
                          <sub>
                            <pi />
                            <sub>
                              <lrf />
                              <pi />
                            </sub>
                          </sub>
                          <cos>
                            <segment_id />
                          </cos>
                        </div>
                      </cos>
                    </div>
                  </mul>
                </sub>
              </sin>
              <sin>
                <sub>
                  <const value="1.5168255663690775" />
                  <lrf />
                </sub>
              </sin>
            </add>
          </cos>
          <div>
            <mul>
              <div>
                <segment_id />
                <pi />
              </div>
              <sin>
                <div>
                  <time />
                  <segment_id />
                </div>
              </sin>
            </mul>
            <cos>
              <div>
                <sub>
                  <add>
                    <lrf />
                    <pi />
                  </add>
                  <add>
                    <segment_id />
                    <sin>
                      <time />
                    </sin>
                  </add>
                </sub>
                <div>
                  <time />
                  <time />
                </div>
              </div>
            </cos>
          </div>
        </mul>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="61.27021190732103" generation="33" index="85" scene="corridor" terrain="rough" map_seed="6649439801040910556" trial_seeds="16893220553859167464">
    <genome version="2">
      <lrf orientation="187" range="97" threshold="94" />
      <horizontal>
        <mul>
          <cos>
            <add>
              <sin>
                <div>
                  <sin>
                    <lrf />
                  </sin>
                  <add>
                    <pi />
                    <lrf />
                  </add>
                </div>
              </sin>
              <sin>
                <sub>
                  <const value="1.5168255663690775" />
                  <lrf />
                </sub>
              </sin>
            </add>
          </cos>
          <div>
            <mul>
              <sub>
                <sub>
                  <cos>
                    <pi />
                  </cos>
                  <cos>
                    <segment_id />
                  </cos>
                </sub>
                <sub>
                  <sin>
                    <segment_id />
                  </sin>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                </sub>
              </sub>
              <sin>
                <div>
                  <time />
                  <segment_id />
                </div>
              </sin>
            </mul>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
          </div>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <time />
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="59.5691133491779" generation="33" index="190" scene="corridor" terrain="rough" map_seed="6649439801040910556" trial_seeds="16893220553859167464">
    <genome version="2">
      <lrf orientation="187" range="185" threshold="227" />
      <horizontal>
        <mul>
          <sub>
            <const value="1.5168255663690775" />
            <lrf />
          </sub>
          <div>
            <time />
            <cos>
              <div>
                <sub>
                  <pi />
                  <sub>
                    <lrf />
                    <pi />
                  </sub>
                </sub>
                <cos>
                  <segment_id />
                </cos>
              </div>
            </cos>
          </div>
        </mul>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sin>
              <segment_id />
            </sin>
            <div>
              <add>
                <mul>
                  <segment_id />
                  <const value="1.1742075728769812" />
                </mul>
                <add>
                  <time />
                  <pi />
                </add>
              </add>
              <sub>
                <sin>
                  <const value="1.4955458535185155" />
                </sin>
                <sin>
                  <pi />
                </sin>
              </sub>
            </div>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="58.25716437824116" generation="33" index="161" scene="corridor" terrain="rough" map_seed="6649439801040910556" trial_seeds="16893220553859167464">
    <genome version="2">
      <lrf orientation="187" range="62" threshold="150" />
      <horizontal>
        <mul>
          <sub>
            <const value="1.5168255663690775" />
            <lrf />
          </sub>
          <div>
            <time />
            <cos>
              <div>
                <sub>
                  <pi />
                  <sub>
                    <lrf />
                    <pi />
                  </sub>
                </sub>
                <cos>
                  <segment_id />
                </cos>
              </div>
            </cos>
          </div>
        </mul>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sin>
              <segment_id />
            </sin>
            <div>
              <add>
                <mul>
                  <segment_id />
                  <const value="1.1742075728769812" />
                </mul>
                <add>
                  <time />
                  <pi />
                </add>
              </add>
              <sub>
                <sin>
                  <const value="1.4955458535185155" />
                </sin>
                <sin>
                  <pi />
                </sin>
              </sub>
            </div>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="57.28573743386858" generation="33" index="0" scene="corridor" terrain="rough" map_seed="6649439801040910556" trial_seeds="16893220553859167464">
    <genome version="2">
      <lrf orientation="187" range="62" threshold="227" />
      <horizontal>
        <mul>
          <sub>
            <const value="1.5168255663690775" />
            <lrf />
          </sub>
          <div>
            <time />
            <cos>
              <div>
                <sub>
                  <pi />
                  <sub>
                    <lrf />
                    <pi />
                  </sub>
                </sub>
                <cos>
                  <segment_id />
                </cos>
              </div>
            </cos>
          </div>
        </mul>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sin>
              <segment_id />
            </sin>
            <div>
              <add>
                <mul>
                  <segment_id />
                  <const value="1.1742075728769812" />
                </mul>
                <add>
                  <time />
                  <pi />
                </add>
              </add>
              <sub>
                <sin>
                  <const value="1.4955458535185155" />
                </sin>
                <sin>
                  <pi />
                </sin>
              </sub>
            </div>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="57.28573743386858" generation="33" index="72" scene="corridor" terrain="rough" map_seed="6649439801040910556" trial_seeds="16893220553859167464">
    <genome version="2">
      <lrf orientation="187" range="62" threshold="227" />
      <horizontal>
        <mul>
          <add>
            <time />
            <time />
          </add>
          <div>
            <time />
            <cos>
              <div>
                <sub>
                  <pi />
                  <sub>
                    <lrf />
                    <pi />
                  </sub>
                </sub>
                <cos>
                  <segment_id />
                </cos>
              </div>
            </cos>
          </div>
        </mul>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sin>
              <segment_id />
            </sin>
            <div>
              <add>
                <mul>
                  <segment_id />
                  <const value="1.1742075728769812" />
                </mul>
                <add>
                  <time />
                  <pi />
                </add>
              </add>
              <sub>
                <sin>
                  <const value="1.4955458535185155" />
                </sin>
                <sin>
                  <pi />
                </sin>
              </sub>
            </div>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="56.74307400692064" generation="0" index="3" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16711284454914766950">
    <genome version="2">
      <lrf orientation="68" range="97" threshold="31" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <add>
            <cos>
              <div>
                <sin>
                  <time />
                </sin>
                <add>
                  <segment_id />
                  <const value="1.7939984005330571" />
                </add>
              </div>
            </cos>
            <pi />
          </add>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <div>
              <pi />
              <segment_id />
            </div>
            <sub>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <sub>
                <div>
                  <const value="0.2828921675629146" />
                  <segment_id />
                </div>
                <add>
                  <pi />
                  <time />
                </add>
              </sub>
            </sub>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="52.26684332556581" generation="4" index="158" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="296990052850055232">
    <genome version="2">
      <lrf orientation="187" range="62" threshold="32" />
      <horizontal>
        <mul>
          <cos>
            <add>
              <sin>
                <add>
                  <pi />
                  <time />
                </add>
              </sin>
              <sin>
                <cos>
                  <segment_id />
                </cos>
              </sin>
            </add>
          </cos>
          <div>
            <mul>
              <add>
                <cos>
                  <time />
                </cos>
                <cos>
                  <pi />
                </cos>
              </add>
              <sin>
                <div>
                  <time />
                  <segment_id />
                </div>
              </sin>
            </mul>
            <cos>
              <div>
                <add>
                  <lrf />
                  <lrf />
                </add>
                <cos>
                  <segment_id />
                </cos>
              </div>
            </cos>
          </div>
        </mul>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
