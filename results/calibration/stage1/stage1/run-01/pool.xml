<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="307.7185138929163">
    <lrf orientation="53" range="173" threshold="231" />
    <horizontal>
      <sub>
        <sin>
          <sub>
            <segment_id />
            <add>
              <sub>
                <sub>
                  <cos>
                    <sin>
                      <const value="1.8200111786423459" />
                    </sin>
                  </cos>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                </sub>
                <div>
                  <cos>
                    <sin>
                      <const value="1.8200111786423459" />
                    </sin>
                  </cos>
                  <pi />
                </div>
              </sub>
              <time />
            </add>
          </sub>
        </sin>
        <sub>
          <pi />
          <pi />
        </sub>
      </sub>
    </horizontal>
    <vertical>
      <sin>
        <adf />
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="259.9761540011612">
    <lrf orientation="53" range="173" threshold="231" />
    <horizontal>
      <sin>
        <sub>
          <segment_id />
          <add>
            <sub>
              <sub>
                <sin>
                  <const value="1.8482738058968309" />
                </sin>
                <cos>
                  <pi />
                </cos>
              </sub>
              <cos>
                <pi />
              </cos>
            </sub>
            <time />
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf />
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="200.494489529337">
    <lrf orientation="53" range="173" threshold="231" />
    <horizontal>
      <sin>
        <sub>
          <segment_id />
          <add>
            <sub>
              <sub>
                <sin>
                  <const value="1.8482738058968309" />
                </sin>
                <sub>
                  <pi />
                  <pi />
                </sub>
              </sub>
              <div>
                <sin>
                  <const value="1.8200111786423459" />
                </sin>
                <pi />
              </div>
            </sub>
            <time />
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf />
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="156.82752571912246">
    <lrf orientation="53" range="173" threshold="231" />
    <horizontal>
      <sub>
        <sin>
          <sub>
            <segment_id />
            <add>
              <sub>
                <sub>
                  <sin>
                    <pi />
                  </sin>
                  <add>
                    <pi />
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </sub>
                <add>
                  <const value="1.8482738058968309" />
                  <sub>
                    <sub>
                      <pi />
                      <pi />
                    </sub>
                    <sin>
                      <const value="1.8200111786423459" />
                    </sin>
                  </sub>
                </add>
              </sub>
              <time />
            </add>
          </sub>
        </sin>
        <sub>
          <pi />
          <pi />
        </sub>
      </sub>
    </horizontal>
    <vertical>
      <add>
        <sin>
          <sin>
            <add>
              <sub>
                <time />
                <segment_id />
              </sub>
              <sin>
                <pi />
              </sin>
            </add>
          </sin>
        </sin>
        <adf />
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="92.41389561877969">
    <lrf orientation="53" range="173" threshold="231" />
    <horizontal>
      <sub>
        <sin>
          <sub>
            <segment_id />
            <add>
              <sub>
                <sub>
                  <sin>
                    <pi />
                  </sin>
                  <sin>
                    <pi />
                  </sin>
                </sub>
                <add>
                  <const value="1.8482738058968309" />
                  <sub>
                    <sub>
                      <pi />
                      <pi />
                    </sub>
                    <sin>
                      <const value="1.8200111786423459" />
                    </sin>
                  </sub>
                </add>
              </sub>
              <time />
            </add>
          </sub>
        </sin>
        <sub>
          <pi />
          <pi />
        </sub>
      </sub>
    </horizontal>
    <vertical>
      <add>
        <sin>
          <sin>
            <add>
              <sub>
                <time />
                <segment_id />
              </sub>
              <sin>
                <pi />
              </sin>
            </add>
          </sin>
        </sin>
        <adf />
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="39.23320167620899">
    <lrf orientation="21" range="230" threshold="193" />
    <horizontal>
      <sub>
        <sin>
          <sub>
            <segment_id />
            <add>
              <sub>
                <sub>
                  <sin>
                    <pi />
                  </sin>
                  <add>
                    <pi />
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </sub>
                <add>
                  <const value="1.8482738058968309" />
                  <sub>
                    <sub>
                      <pi />
                      <pi />
                    </sub>
                    <sin>
                      <const value="1.8200111786423459" />
                    </sin>
                  </sub>
                </add>
              </sub>
              <time />
            </add>
          </sub>
        </sin>
        <sin>
          <pi />
        </sin>
      </sub>
    </horizontal>
    <vertical>
      <sin>
        <time />
      </sin>
    </vertical>
  </genome>
</genomes>
